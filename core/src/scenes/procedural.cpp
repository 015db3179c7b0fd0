#include "sosvr/core/scenes/procedural.hpp"

#include <cmath>
#include <initializer_list>

#include <glm/common.hpp>

namespace sosvr {

std::uint64_t hash3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t salt) {
  // splitmix64 finalizer over a combination of the inputs.
  std::uint64_t h = salt * 0x9E3779B97F4A7C15ull;
  for (std::int64_t v : {x, y, z}) {
    h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
  }
  return h;
}

double hashUnit(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t salt) {
  return static_cast<double>(hash3(x, y, z, salt) >> 11) * (1.0 / 9007199254740992.0);
}

double valueNoise(const glm::dvec3& p, std::uint64_t salt) {
  const glm::dvec3 f = glm::floor(p);
  const glm::dvec3 t = p - f;
  const glm::dvec3 s = t * t * (3.0 - 2.0 * t);
  const auto x = static_cast<std::int64_t>(f.x), y = static_cast<std::int64_t>(f.y), z = static_cast<std::int64_t>(f.z);
  auto v = [&](int dx, int dy, int dz) { return hashUnit(x + dx, y + dy, z + dz, salt); };
  auto lerp = [](double a, double b, double w) { return a + (b - a) * w; };
  return lerp(lerp(lerp(v(0, 0, 0), v(1, 0, 0), s.x), lerp(v(0, 1, 0), v(1, 1, 0), s.x), s.y),
              lerp(lerp(v(0, 0, 1), v(1, 0, 1), s.x), lerp(v(0, 1, 1), v(1, 1, 1), s.x), s.y), s.z);
}

double fractalNoise(const glm::dvec3& p, std::uint64_t salt) {
  double sum = 0.0, amplitude = 0.5, total = 0.0;
  glm::dvec3 q = p;
  for (int octave = 0; octave < 4; ++octave) {
    sum += amplitude * valueNoise(q, salt + static_cast<std::uint64_t>(octave));
    total += amplitude;
    amplitude *= 0.5;
    q *= 2.03;
  }
  return sum / total;
}

}  // namespace sosvr
