// Shading of Scene hits (procedural textures, sun with shadows, Phong highlight and one mirror bounce for specular
// materials) and the backgrounds at infinity, which depend on direction alone.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sosvr/core/scenes/procedural.hpp"
#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

namespace {

using glm::dvec3;
constexpr double kInf = std::numeric_limits<double>::infinity();

double fract(double v) { return v - std::floor(v); }

dvec3 textureColor(const Texture& tex, const dvec3& p) {
  switch (tex.kind) {
    case Texture::Kind::Solid: return tex.colorA;
    case Texture::Kind::Checker: {
      const glm::dvec3 c = glm::floor(p / tex.scale);
      const bool odd = (static_cast<long long>(c.x + c.y + c.z) & 1) != 0;
      // Fine grain inside each cell so that resampling error shows everywhere, not only at cell edges.
      const double grain = 0.85 + 0.3 * valueNoise(p * (8.0 / tex.scale), 7);
      return (odd ? tex.colorB : tex.colorA) * grain;
    }
    case Texture::Kind::Bricks: {
      const double h = tex.scale, w = 2.0 * tex.scale;
      const double row = std::floor(p.y / h);
      const double u = p.x + p.z + (static_cast<long long>(row) % 2 != 0 ? 0.5 * w : 0.0);
      const double col = std::floor(u / w);
      if (fract(p.y / h) < 0.08 || fract(u / w) < 0.04) return tex.colorB;
      const double tone = 0.75 + 0.5 * hashUnit(static_cast<long long>(row), static_cast<long long>(col), 0, 3);
      return tex.colorA * tone * (0.85 + 0.3 * valueNoise(p * (12.0 / tex.scale), 5));
    }
    case Texture::Kind::Noise: {
      const double n = fractalNoise(p / tex.scale, 11);
      return glm::mix(tex.colorA, tex.colorB, std::clamp(1.6 * n - 0.3, 0.0, 1.0));
    }
  }
  return tex.colorA;
}

// A star per cube-map cell with some probability, each a small Gaussian of angular width kStarSigma, plus a faint
// nebula so that the far field has texture too.
dvec3 starField(const dvec3& d) {
  constexpr int kCells = 64;
  constexpr double kStarSigma = 0.0025;  // radians: about 1.6 px of a 4096-wide panorama
  const dvec3 a = glm::abs(d);
  const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  const double major = d[axis];
  const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
  const double u = d[ua] / std::abs(major), v = d[va] / std::abs(major);
  const int face = axis * 2 + (major > 0.0 ? 1 : 0);
  const int cu = static_cast<int>(std::floor((u + 1.0) * 0.5 * kCells));
  const int cv = static_cast<int>(std::floor((v + 1.0) * 0.5 * kCells));
  dvec3 sum(0.0);
  for (int du = -1; du <= 1; ++du) {
    for (int dv = -1; dv <= 1; ++dv) {
      const int i = cu + du, j = cv + dv;
      if (i < 0 || j < 0 || i >= kCells || j >= kCells) continue;
      if (hashUnit(face, i, j, 101) > 0.35) continue;
      dvec3 s(0.0);
      s[axis] = major > 0.0 ? 1.0 : -1.0;
      s[ua] = (i + 0.2 + 0.6 * hashUnit(face, i, j, 102)) / kCells * 2.0 - 1.0;
      s[va] = (j + 0.2 + 0.6 * hashUnit(face, i, j, 103)) / kCells * 2.0 - 1.0;
      s = glm::normalize(s);
      const dvec3 diff = d - s;
      const double falloff = std::exp(-glm::dot(diff, diff) / (kStarSigma * kStarSigma));
      if (falloff < 1e-6) continue;
      const double brightness = 0.4 + 3.0 * std::pow(hashUnit(face, i, j, 104), 4.0);
      const double tint = hashUnit(face, i, j, 105);
      sum += brightness * falloff * glm::mix(dvec3(0.7, 0.8, 1.0), dvec3(1.0, 0.85, 0.6), tint);
    }
  }
  const double nebula = fractalNoise(d * 3.0, 17);
  return sum + 0.02 * nebula * nebula * dvec3(0.6, 0.3, 0.9);
}

dvec3 sky(const dvec3& d, const dvec3& sunDirection, const dvec3& sunColor) {
  const double up = std::clamp(d.y, -1.0, 1.0);
  dvec3 color = up >= 0.0 ? glm::mix(dvec3(0.75, 0.82, 0.95), dvec3(0.12, 0.28, 0.75), std::pow(up, 0.6))
                          : glm::mix(dvec3(0.45, 0.42, 0.38), dvec3(0.15, 0.13, 0.11), std::pow(-up, 0.5));
  if (up > 0.0) {
    // Clouds on a plane high above, seen by direction only.
    const dvec3 q(d.x / (up + 0.08), 0.0, d.z / (up + 0.08));
    const double c = std::clamp(1.8 * fractalNoise(q * 1.5, 23) - 0.7, 0.0, 1.0);
    color = glm::mix(color, dvec3(0.95), c * std::min(1.0, up * 6.0));
  }
  const double glow = std::max(0.0, glm::dot(d, sunDirection));
  return color + sunColor * (0.6 * std::pow(glow, 400.0) + 0.1 * std::pow(glow, 12.0));
}

}  // namespace

dvec3 Scene::backgroundRadiance(const dvec3& direction) const {
  return background == Background::Stars ? starField(direction) : sky(direction, sunDirection, sunColor);
}

dvec3 Scene::radiance(const dvec3& origin, const dvec3& direction, double* distance) const {
  const auto hit = intersect(origin, direction);
  if (distance) *distance = hit ? hit->t : kInf;
  if (!hit) return backgroundRadiance(direction);
  const Material& m = materials[static_cast<size_t>(hit->material)];
  const dvec3 p = origin + hit->t * direction;
  const dvec3 n = hit->normal;
  // Offset proportional to the point's magnitude: enough to leave the surface in double precision.
  const dvec3 lifted = p + n * (1e-7 * (1.0 + glm::length(p)));
  const double nDotL = glm::dot(n, sunDirection);
  const double visible = nDotL > 0.0 && !(shadows && occluded(lifted, sunDirection, 0.0, kInf)) ? 1.0 : 0.0;
  const dvec3 base = textureColor(m.texture, hit->local);
  dvec3 color = base * (ambient * (0.75 + 0.25 * n.y) + sunColor * std::max(nDotL, 0.0) * visible);
  if (m.specular != dvec3(0.0)) {
    // View-dependent terms: the sun's Phong highlight and a mirror bounce of the scene (no further bounces).
    const dvec3 reflected = glm::reflect(direction, n);
    color += m.specular * sunColor * visible * std::pow(std::max(0.0, glm::dot(reflected, sunDirection)), m.shininess);
    const auto bounce = intersect(lifted, reflected);
    dvec3 mirror = backgroundRadiance(reflected);
    if (bounce) {
      const Material& bm = materials[static_cast<size_t>(bounce->material)];
      const dvec3 bn = bounce->normal;
      mirror = textureColor(bm.texture, bounce->local) * (ambient * (0.75 + 0.25 * bn.y) +
                                                         sunColor * std::max(glm::dot(bn, sunDirection), 0.0));
    }
    color += 0.5 * m.specular * mirror;
  }
  return color;
}

}  // namespace sosvr
