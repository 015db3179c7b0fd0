#pragma once
// The built-in analytic scenes, seeded and deterministic: study (the paper's test scene), specular, room, outdoor,
// corridor, thin. Six in all, as in the paper's evaluation; each also moves, for sequences with exact ground truth.
#include <cstdint>
#include <string_view>
#include <vector>

#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

struct BuiltinSceneInfo {
  std::string_view name;
  std::string_view description;
  std::string_view motion;  ///< what moves in a moving sequence of it
};

/// Every built-in scene, the default (`study`) first.
const std::vector<BuiltinSceneInfo>& builtinScenes();

inline constexpr std::string_view kDefaultScene = "study";

/// Builds a built-in scene (hierarchy built, ready to trace) at `seconds` into its seeded motion (docs/sequences.md,
/// "Moving scenes"; each scene's `motion` says what moves, its background and structure never do); at 0 s the still
/// scene. Throws sosvr::Error naming the known scenes for an unknown name, or for a time that is not finite.
Scene makeBuiltinScene(std::string_view name, std::uint64_t seed = 1, double seconds = 0.0);

}  // namespace sosvr
