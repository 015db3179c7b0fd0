// Evaluates the shared SOS geometry for one input per fragment, for the GL test against core's double version.
// uDirection 0: input = homogeneous point, output = sosInverseMap. 1: input = (azimuth, elevation, inverse depth),
// output = sosForwardMap.
#include "sos_geometry.glsl"

uniform highp sampler2D uInput;  // RGBA32F, one input per texel, read with texelFetch
uniform SosGeometry uSos;
uniform vec2 uPanorama;
uniform int uDirection;

out vec4 oResult;

void main() {
  vec4 value = texelFetch(uInput, ivec2(gl_FragCoord.xy), 0);
  if (uDirection == 0) {
    oResult = sosInverseMap(uSos, uPanorama, value);
  } else {
    oResult = sosForwardMap(uSos, uPanorama, value.x, value.y, value.z);
  }
}
