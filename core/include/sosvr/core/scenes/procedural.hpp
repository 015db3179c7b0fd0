#pragma once
// Deterministic procedural functions behind the scene textures and backgrounds: hashing and value noise.
#include <cstdint>

#include <glm/vec3.hpp>

namespace sosvr {

/// A well-mixed 64-bit hash of three integers and a salt.
std::uint64_t hash3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t salt = 0);
/// hash3 mapped to [0, 1).
double hashUnit(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t salt = 0);
/// Smooth value noise in [0, 1] with unit feature size.
double valueNoise(const glm::dvec3& p, std::uint64_t salt = 0);
/// Four octaves of value noise, in [0, 1].
double fractalNoise(const glm::dvec3& p, std::uint64_t salt = 0);

}  // namespace sosvr
