#include "sosvr/core/data/blender_sequence.hpp"

#include "data/json_fields.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_manifest.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

using nlohmann::json;
using namespace json_fields;
constexpr int kSequenceFormatVersion = 1;

std::int64_t frameNumber(const json& doc, const char* key, const std::string& source) {
  const json& v = field(doc, key, source);
  if (!v.is_number_integer()) throw Error(source + ": \"" + key + "\" must be a whole frame number");
  return v.get<std::int64_t>();
}

}  // namespace

BlenderSequence parseBlenderSequence(std::span<const std::byte> bytes, const std::string& source) {
  const json doc = parseDocument(bytes, source);
  requireFormat(doc, "blender_sos_sequence", kSequenceFormatVersion, source);
  BlenderSequence s;
  const std::string fps = text(doc, "fps", source);
  try {
    s.rate = parseFrameRate(fps);
  } catch (const Error& e) {
    throw Error(source + ": \"fps\": " + e.what());
  }
  s.frameStart = frameNumber(doc, "frame_start", source);
  s.frameEnd = frameNumber(doc, "frame_end", source);
  if (s.frameEnd < s.frameStart || s.frameEnd - s.frameStart >= kMaxSequenceFrames)
    throw Error(source + ": \"frame_end\" " + std::to_string(s.frameEnd) + " must be at or after \"frame_start\" " +
                std::to_string(s.frameStart) + " (at most " + std::to_string(kMaxSequenceFrames) + " frames)");
  const json& frames = field(doc, "frames", source);
  const auto count = static_cast<size_t>(s.frameEnd - s.frameStart + 1);
  if (!frames.is_array() || frames.size() != count)
    throw Error(source + ": \"frames\" must be an array of " + std::to_string(count) + " folders (frame " +
                std::to_string(s.frameStart) + " to " + std::to_string(s.frameEnd) + ")");
  for (size_t k = 0; k < frames.size(); ++k)
    s.frames.push_back(relativeFile(json{{"folder", frames[k]}}, "folder", source + ": frames[" + std::to_string(k) + "]"));
  if (doc.contains("blender") && doc["blender"].is_string()) s.blenderVersion = doc["blender"].get<std::string>();
  return s;
}

std::optional<BlenderSequence> readBlenderSequence(const std::filesystem::path& folder) {
  const std::filesystem::path manifest = folder / "blender_sequence.json";
  std::error_code ec;
  if (!std::filesystem::exists(manifest, ec)) return std::nullopt;
  return parseBlenderSequence(readFileBytes(manifest), manifest.string());
}

}  // namespace sosvr
