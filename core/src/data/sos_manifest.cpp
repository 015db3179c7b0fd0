#include "sosvr/core/data/sos_manifest.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "data/json_fields.hpp"
#include "sosvr/core/data/frame_pattern.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr {

namespace {

using nlohmann::json;
using namespace json_fields;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

SequenceInfo parseSequence(const json& doc, const std::array<PanoramaFiles, 4>& files, const DepthEncoding& encoding,
                           const std::string& source) {
  const std::string where = source + ": sequence";
  const json& sequence = doc["sequence"];
  if (!sequence.is_object()) throw Error(source + ": \"sequence\" must be an object");
  SequenceInfo s;
  const json& fps = field(sequence, "fps", where);
  try {
    if (fps.is_number_unsigned()) s.rate = parseFrameRate(std::to_string(fps.get<std::uint64_t>()));
    else if (fps.is_string()) s.rate = parseFrameRate(fps.get<std::string>());
    else throw Error("\"fps\" must be a whole number or a string \"N/D\"");
    const json& frames = field(sequence, "frames", where);
    if (!frames.is_number_unsigned() || frames.get<std::uint64_t>() < 1 || frames.get<std::uint64_t>() > kMaxSequenceFrames)
      throw Error("\"frames\" must be a whole number from 1 to " + std::to_string(kMaxSequenceFrames));
    s.frames = frames.get<std::int64_t>();
    if (sequence.contains("first")) {
      const json& first = sequence["first"];
      if (!first.is_number_unsigned() || first.get<std::uint64_t>() > 999'999'999) throw Error("\"first\" must be a whole number from 0 to 999999999");
      s.firstNumber = first.get<std::int64_t>();
    }
    if (sequence.contains("scene_moves")) {
      if (!sequence["scene_moves"].is_boolean()) throw Error("\"scene_moves\" must be true or false");
      s.sceneMoves = sequence["scene_moves"].get<bool>();
      if (s.sceneMoves && !doc.contains("scene")) throw Error("\"scene_moves\" needs the \"scene\" that moves");
    }
    for (size_t i = 0; i < 4; ++i) {
      const std::string name(panoramaName(kPanoramas[i]));
      for (const auto& [what, pattern] : {std::pair{"color", &files[i].color}, std::pair{"depth", &files[i].depth}}) {
        try {
          if (!isVideoStreamName(*pattern)) validateFramePattern(*pattern);
          else if (std::string(what) == "depth" && encoding.type != DepthEncodingType::InverseU16)
            throw Error("video depth '" + *pattern + "' carries inverse_u16 codes: \"depth_encoding\" must be inverse_u16");
        } catch (const Error& e) {
          throw Error(name + " " + what + ": " + e.what());
        }
      }
    }
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  return s;
}

}  // namespace

double SosManifest::sceneSeconds(std::int64_t frame) const {
  return sequence && sequence->sceneMoves ? sequence->rate.secondsOf(frame) : 0.0;
}

PanoramaFiles SosManifest::filesOf(size_t k, std::int64_t frame) const {
  if (!sequence) {
    if (frame != 0) throw Error("frame " + std::to_string(frame) + " of a still dataset (it has frame 0 only)");
    return panoramas[k];
  }
  if (frame < 0 || frame >= sequence->frames)
    throw Error("frame " + std::to_string(frame) + " is outside the sequence's " + std::to_string(sequence->frames) + " frames (0 to " +
                std::to_string(sequence->frames - 1) + ")");
  const std::int64_t number = sequence->firstNumber + frame;
  auto nameOf = [&](const std::string& file) { return isVideoStreamName(file) ? file : framePatternName(file, number); };
  return {nameOf(panoramas[k].color), nameOf(panoramas[k].depth)};
}

SosManifest parseSosManifest(std::span<const std::byte> bytes, const std::string& source) {
  const json doc = parseDocument(bytes, source);
  if (!doc.is_object()) throw Error(source + ": top level must be a JSON object");
  if (text(doc, "format", source) != "sos") throw Error(source + ": \"format\" must be \"sos\"");
  const json& version = field(doc, "version", source);
  if (!version.is_number_integer()) throw Error(source + ": \"version\" must be an integer");
  SosManifest m;
  m.version = version.get<int>();
  if (m.version != kSosFormatVersion)
    throw Error(source + ": unsupported version " + std::to_string(m.version) + " (this sosvr reads version " +
                std::to_string(kSosFormatVersion) + ")");

  m.params.radius = number(doc, "radius", source);
  m.params.halfHeight = number(doc, "half_height", source);
  if (doc.contains("radius_profile")) {
    try {
      m.params.profile = parseRadiusProfile(text(doc, "radius_profile", source));
    } catch (const Error& e) {
      throw Error(source + ": " + e.what());
    }
  }
  if (doc.contains("pole_merge")) {
    const json& pm = doc["pole_merge"];
    if (!pm.is_object()) throw Error(source + ": \"pole_merge\" must be an object");
    m.params.poleMergeFrom = number(pm, "from_deg", source + ": pole_merge") * kDegree;
    m.params.poleMergeTo = number(pm, "to_deg", source + ": pole_merge") * kDegree;
  }
  try {
    m.params.validate();
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }

  m.panoramas = panoramaFiles(doc, source);

  const json& encoding = field(doc, "depth_encoding", source);
  if (!encoding.is_object()) throw Error(source + ": \"depth_encoding\" must be an object");
  try {
    m.depthEncoding.type = parseDepthEncodingType(text(encoding, "type", source + ": depth_encoding"));
    if (m.depthEncoding.type == DepthEncodingType::InverseU16) {
      m.depthEncoding.near = number(encoding, "near", source + ": depth_encoding");
      m.depthEncoding.far = distanceOrInf(encoding, "far", source + ": depth_encoding");
    }
    m.depthEncoding.validate();
  } catch (const Error& e) {
    const std::string what = e.what();
    throw Error(what.rfind(source, 0) == 0 ? what : source + ": " + what);
  }
  if (doc.contains("scene")) m.scene = text(doc, "scene", source);
  if (doc.contains("scene_seed")) {
    if (!doc["scene_seed"].is_number_unsigned()) throw Error(source + ": \"scene_seed\" must be a non-negative integer");
    m.sceneSeed = doc["scene_seed"].get<std::uint64_t>();
  }
  if (doc.contains("sequence")) m.sequence = parseSequence(doc, m.panoramas, m.depthEncoding, source);
  return m;
}

std::string serializeSosManifest(const SosManifest& m) {
  json doc;
  doc["format"] = "sos";
  doc["version"] = m.version;
  doc["radius"] = m.params.radius;
  doc["half_height"] = m.params.halfHeight;
  doc["radius_profile"] = std::string(radiusProfileName(m.params.profile));
  if (m.params.profile == RadiusProfile::PoleMerge)
    doc["pole_merge"] = {{"from_deg", m.params.poleMergeFrom / kDegree}, {"to_deg", m.params.poleMergeTo / kDegree}};
  json panoramas = json::object();
  for (size_t i = 0; i < 4; ++i)
    panoramas[std::string(panoramaName(kPanoramas[i]))] = {{"color", m.panoramas[i].color}, {"depth", m.panoramas[i].depth}};
  doc["panoramas"] = panoramas;
  json encoding = {{"type", std::string(depthEncodingName(m.depthEncoding.type))}};
  if (m.depthEncoding.type == DepthEncodingType::InverseU16) {
    encoding["near"] = m.depthEncoding.near;
    if (std::isinf(m.depthEncoding.far)) encoding["far"] = "inf";
    else encoding["far"] = m.depthEncoding.far;
  }
  doc["depth_encoding"] = encoding;
  if (!m.scene.empty()) {
    doc["scene"] = m.scene;
    doc["scene_seed"] = m.sceneSeed;
  }
  if (m.sequence) {
    doc["sequence"] = {{"fps", frameRateText(m.sequence->rate)}, {"frames", m.sequence->frames}};
    if (m.sequence->firstNumber != 0) doc["sequence"]["first"] = m.sequence->firstNumber;
    if (m.sequence->sceneMoves) doc["sequence"]["scene_moves"] = true;
  }
  return doc.dump(2) + "\n";
}

}  // namespace sosvr
