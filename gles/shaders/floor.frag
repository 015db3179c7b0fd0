// The speed floor of `sosvr bench`: one read of one panorama per eye pixel by direction, one write. Any renderer that
// looks at every panorama must cost at least this many passes of this.
#include "sos_geometry.glsl"

uniform highp sampler2D uColor;
uniform mat3 uEyeToWorld;
uniform vec4 uTangents;
uniform vec2 uSize;

out vec4 oColor;

void main() {
  vec2 tangent = vec2(uTangents.x + gl_FragCoord.x / uSize.x * (uTangents.y - uTangents.x),
                      uTangents.z - gl_FragCoord.y / uSize.y * (uTangents.z - uTangents.w));
  vec3 ray = uEyeToWorld * normalize(vec3(tangent, -1.0));
  vec2 xy = sosPixelOf(vec2(textureSize(uColor, 0)), atan(ray.x, -ray.z), atan(ray.y, length(ray.xz)));
  oColor = vec4(texelFetch(uColor, ivec2(xy), 0).rgb, 1.0);
}
