#pragma once
// The built-in analytic scenes, seeded and deterministic: study (the paper's test scene), specular, room, outdoor,
// corridor, thin. Six in all, as in the paper's evaluation.
#include <cstdint>
#include <string_view>
#include <vector>

#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

struct BuiltinSceneInfo {
  std::string_view name;
  std::string_view description;
};

/// Every built-in scene, the default (`study`) first.
const std::vector<BuiltinSceneInfo>& builtinScenes();

inline constexpr std::string_view kDefaultScene = "study";

/// Builds a built-in scene (hierarchy built, ready to trace). Throws sosvr::Error naming the known scenes otherwise.
Scene makeBuiltinScene(std::string_view name, std::uint64_t seed = 1);

}  // namespace sosvr
