#pragma once
// An animation rendered by tools/blender/render_sos.py --frame-start A --frame-end B: blender_sequence.json names the
// frame rate and a render folder per frame (each a blender_sos.json folder, its views the truth of that frame).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sosvr/core/playback/frame_rate.hpp"

namespace sosvr {

struct BlenderSequence {
  FrameRate rate;                              ///< "fps": "30", "30000/1001"
  std::int64_t frameStart = 0, frameEnd = 0;   ///< Blender's frame numbers, both included
  std::vector<std::string> frames;             ///< each frame's render folder, relative: "frames/00000", …
  std::string blenderVersion;
};

/// Parses blender_sequence.json (a pure function over bytes). Throws sosvr::Error naming `source` and the field for
/// bad JSON, a wrong format or version, a frame count that disagrees with the frame numbers, or a folder name
/// leaving the render folder.
BlenderSequence parseBlenderSequence(std::span<const std::byte> json, const std::string& source);

/// `folder`/blender_sequence.json parsed, or nullopt where the folder holds none (a still render).
std::optional<BlenderSequence> readBlenderSequence(const std::filesystem::path& folder);

}  // namespace sosvr
