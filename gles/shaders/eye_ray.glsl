// The world direction through an eye pixel (DESIGN.md's camera model: -z forward, +y up, the target's row 0 at the
// image's top): `pixel` in target pixels (gl_FragCoord.xy), `size` the target's, `tangents` tan(left), tan(right),
// tan(up), tan(down) of the asymmetric field of view.
vec3 eyeRay(mat3 eyeToWorld, vec4 tangents, vec2 size, vec2 pixel) {
  vec2 tangent = vec2(tangents.x + pixel.x / size.x * (tangents.y - tangents.x),
                      tangents.z - pixel.y / size.y * (tangents.z - tangents.w));
  return normalize(eyeToWorld * normalize(vec3(tangent, -1.0)));
}
