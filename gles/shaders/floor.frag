// The speed floor of `sosvr bench`: one read of one panorama per eye pixel by direction, one write. Any renderer that
// looks at every panorama must cost at least this many passes of this.
#include "sos_geometry.glsl"
#include "eye_ray.glsl"

uniform highp sampler2D uColor;
uniform mat3 uEyeToWorld;
uniform vec4 uTangents;
uniform vec2 uSize;

out vec4 oColor;

void main() {
  vec3 ray = eyeRay(uEyeToWorld, uTangents, uSize, gl_FragCoord.xy);
  vec2 xy = sosPixelOf(vec2(textureSize(uColor, 0)), atan(ray.x, -ray.z), atan(ray.y, length(ray.xz)));
  oColor = vec4(texelFetch(uColor, ivec2(xy), 0).rgb, 1.0);
}
