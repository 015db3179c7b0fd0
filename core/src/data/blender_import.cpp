#include "sosvr/core/data/blender_import.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "data/json_fields.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace json_fields;
constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr int kBlenderFormatVersion = 1;

std::vector<double> numbers(const json& object, const char* key, size_t count, const std::string& where) {
  const json& v = field(object, key, where);
  if (!v.is_array() || v.size() != count) throw Error(where + ": \"" + key + "\" must be an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const json& x : v) {
    if (!x.is_number()) throw Error(where + ": \"" + key + "\" must be an array of " + std::to_string(count) + " numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

int positiveSize(double v, const std::string& where) {
  if (!(v >= 1.0 && v <= kMaxImageSide && v == std::floor(v)))
    throw Error(where + ": a size must be a whole number of pixels in 1.." + std::to_string(kMaxImageSide));
  return static_cast<int>(v);
}

void requireText(const json& object, const char* key, const std::string& expected, const std::string& where) {
  const std::string value = text(object, key, where);
  if (value != expected)
    throw Error(where + ": \"" + key + "\" is \"" + value + "\"; this sosvr reads \"" + expected + "\"");
}

GroundTruthCamera parseViewCamera(const json& views, const std::string& where) {
  GroundTruthCamera camera;
  camera.width = positiveSize(number(views, "width", where), where);
  camera.height = positiveSize(number(views, "height", where), where);
  const auto fov = numbers(views, "fov_deg", 4, where);
  camera.fov = {fov[0] * kDegree, fov[1] * kDegree, fov[2] * kDegree, fov[3] * kDegree};
  try {
    camera.fov.validate();
  } catch (const Error& e) {
    throw Error(where + ": \"fov_deg\": " + e.what());
  }
  return camera;
}

// Multilayer EXR channels of the render's view layer.
DecodedImage readChannels(const fs::path& path, const std::string& layer, const std::vector<std::string>& names) {
  std::vector<std::string> channels;
  for (const auto& n : names) channels.push_back(layer + "." + n);
  return decodeImageChannels(readFileBytes(path), path.string(), channels);
}

ColorImage readCyclesColor(const fs::path& path, const BlenderRender& render) {
  const DecodedImage image = readChannels(path, render.viewLayer, {"Combined.R", "Combined.G", "Combined.B"});
  return toColorImage(image, path.string());  // float EXR: scene-linear as Cycles rendered it
}

DepthImage readCyclesDepth(const fs::path& path, const BlenderRender& render) {
  const DecodedImage image = readChannels(path, render.viewLayer, {"Depth.Z"});
  DepthImage z(image.width, image.height);
  z.values = image.samples;
  for (size_t i = 0; i < z.values.size(); ++i)
    if (std::isnan(z.values[i]) || z.values[i] < 0.0f)
      throw Error(path.string() + ": invalid Z " + std::to_string(z.values[i]) + " at pixel " +
                  std::to_string(i % static_cast<size_t>(z.width)) + "," + std::to_string(i / static_cast<size_t>(z.width)));
  return z;
}

void requireSize(const fs::path& path, int width, int height, int expectedWidth, int expectedHeight) {
  if (width != expectedWidth || height != expectedHeight)
    throw Error(path.string() + ": " + std::to_string(width) + "x" + std::to_string(height) + " pixels, blender_sos.json says " +
                std::to_string(expectedWidth) + "x" + std::to_string(expectedHeight));
}

bool isBackground(float z, double backgroundDepth) { return std::isinf(z) || z >= backgroundDepth * (1.0 - 1e-6); }

}  // namespace

BlenderRender parseBlenderRender(std::span<const std::byte> bytes, const std::string& source) {
  const json doc = parseDocument(bytes, source);
  requireFormat(doc, "blender_sos", kBlenderFormatVersion, source);
  requireText(doc, "depth", "distance_from_ring_centre", source);
  BlenderRender r;
  r.params.radius = number(doc, "radius", source);
  r.params.halfHeight = number(doc, "half_height", source);
  const std::string profile = text(doc, "radius_profile", source);
  if (profile == "constant") {
    r.params.profile = RadiusProfile::Constant;
  } else if (profile == "pole_merge") {
    r.params.profile = RadiusProfile::PoleMerge;
    const auto angles = numbers(doc, "pole_merge_deg", 2, source);
    r.params.poleMergeFrom = angles[0] * kDegree;
    r.params.poleMergeTo = angles[1] * kDegree;
  } else {
    throw Error(source + ": \"radius_profile\" must be \"constant\" or \"pole_merge\" (what Cycles renders), not \"" + profile + "\"");
  }
  try {
    r.params.validate();
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  const auto size = numbers(doc, "size", 2, source);
  r.width = positiveSize(size[0], source + ": size");
  r.height = positiveSize(size[1], source + ": size");
  r.viewLayer = text(doc, "view_layer", source);
  r.backgroundDepth = number(doc, "background_depth", source);
  if (!(r.backgroundDepth > 0.0) || !std::isfinite(r.backgroundDepth))
    throw Error(source + ": \"background_depth\" must be a finite distance > 0");
  if (doc.contains("blender") && doc["blender"].is_string()) r.blenderVersion = doc["blender"].get<std::string>();

  r.panoramas = panoramaFiles(doc, source);

  if (doc.contains("views")) {
    const std::string where = source + ": views";
    const json& views = doc["views"];
    if (!views.is_object()) throw Error(where + " must be an object");
    requireText(views, "depth", "camera_z", where);
    r.views.camera = parseViewCamera(views, where);
    const json& poses = field(views, "poses", where);
    if (!poses.is_array() || poses.empty()) throw Error(where + ": \"poses\" must be a non-empty array");
    for (size_t k = 0; k < poses.size(); ++k) {
      const std::string at = where + ": poses[" + std::to_string(k) + "]";
      const json& p = poses[k];
      if (!p.is_object()) throw Error(at + " must be an object");
      TrajectorySample view;
      view.name = text(p, "name", at);
      if (view.name.find_first_of("/\\,\"") != std::string::npos || view.name[0] == '.')
        throw Error(at + ": name '" + view.name + "' is not a plain file name");
      for (const auto& other : r.views.views)
        if (other.name == view.name) throw Error(at + ": name '" + view.name + "' appears twice");
      view.t = static_cast<double>(k) / 90.0;
      const auto position = numbers(p, "position", 3, at);
      const auto q = numbers(p, "orientation_xyzw", 4, at);
      try {
        view.pose = makePose({position[0], position[1], position[2]}, quatFromXyzw(q[0], q[1], q[2], q[3]));
      } catch (const Error& e) {
        throw Error(at + ": " + e.what());
      }
      r.views.views.push_back(view);
      r.viewFiles.push_back({relativeFile(p, "color", at), relativeFile(p, "depth", at)});
    }
  }
  return r;
}

DepthImage panoramaDistanceFromCycles(const DepthImage& z, const SosParams& params, double backgroundDepth, size_t* clamped) {
  DepthImage d(z.width, z.height);
  const PanoramaGrid grid{z.width, z.height};
  size_t tooNear = 0;
  for (int row = 0; row < z.height; ++row) {
    const double r = params.rayOriginRadius(grid.elevation(row + 0.5));
    for (int col = 0; col < z.width; ++col) {
      const double zc = z.at(col, row);
      if (isBackground(static_cast<float>(zc), backgroundDepth)) {
        d.set(col, row, std::numeric_limits<float>::infinity());
        continue;
      }
      // (Z − r)(Z + r) keeps its precision where Z is close to r.
      const double squared = (zc - r) * (zc + r);
      const double distance = squared > 0.0 ? std::sqrt(squared) : 0.0;
      if (distance < kMinImportedDistance) ++tooNear;
      d.set(col, row, std::max(static_cast<float>(distance), kMinImportedDistance));
    }
  }
  if (clamped) *clamped += tooNear;
  return d;
}

DepthImage viewDistanceFromCycles(const DepthImage& z, const GroundTruthCamera& camera, double backgroundDepth) {
  const EyeCamera eye{Pose{}, camera.fov, camera.width, camera.height};
  DepthImage d(z.width, z.height);
  for (int v = 0; v < z.height; ++v) {
    for (int u = 0; u < z.width; ++u) {
      const float zc = z.at(u, v);
      if (isBackground(zc, backgroundDepth)) {
        d.set(u, v, std::numeric_limits<float>::infinity());
        continue;
      }
      const glm::dvec3 ray = eye.localRay(u + 0.5, v + 0.5);  // unit, looking down −z
      d.set(u, v, std::max(static_cast<float>(zc / -ray.z), kMinImportedDistance));
    }
  }
  return d;
}

BlenderRender readBlenderRender(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string() + ": Blender render folder not found");
  const fs::path manifest = folder / "blender_sos.json";
  return parseBlenderRender(readFileBytes(manifest), manifest.string());
}

SosDataset importBlenderSos(const fs::path& folder, const BlenderRender& render, size_t* clamped) {
  SosDataset dataset;
  dataset.manifest.params = render.params;
  dataset.manifest.depthEncoding.type = DepthEncodingType::Distance;
  for (size_t i = 0; i < 4; ++i) {
    const fs::path colorPath = folder / render.panoramas[i].color, depthPath = folder / render.panoramas[i].depth;
    PanoramaImages& p = dataset.panoramas[i];
    p.color = readCyclesColor(colorPath, render);
    const DepthImage z = readCyclesDepth(depthPath, render);
    requireSize(colorPath, p.color.width, p.color.height, render.width, render.height);
    requireSize(depthPath, z.width, z.height, render.width, render.height);
    p.depth = panoramaDistanceFromCycles(z, render.params, render.backgroundDepth, clamped);
    dataset.manifest.panoramas[i] = render.panoramas[i];
  }
  validateSosDataset(dataset, folder.string());
  return dataset;
}

EyeView importBlenderView(const fs::path& folder, const BlenderRender& render, size_t view) {
  const PanoramaFiles& files = render.viewFiles.at(view);
  const GroundTruthCamera& camera = render.views.camera;
  EyeView out;
  const fs::path colorPath = folder / files.color, depthPath = folder / files.depth;
  out.color = readCyclesColor(colorPath, render);
  const DepthImage z = readCyclesDepth(depthPath, render);
  requireSize(colorPath, out.color.width, out.color.height, camera.width, camera.height);
  requireSize(depthPath, z.width, z.height, camera.width, camera.height);
  out.distance = viewDistanceFromCycles(z, camera, render.backgroundDepth);
  return out;
}

namespace {

// Whether `folder` is a Blender render folder (blender_sos.json, no sos.json), which has frame 0 only.
bool isBlenderRenderFolder(const fs::path& folder, std::int64_t frame) {
  std::error_code ec;
  if (fs::exists(folder / "sos.json", ec) || !fs::exists(folder / "blender_sos.json", ec)) return false;
  if (frame != 0) throw Error(folder.string() + ": frame " + std::to_string(frame) + " of a Blender render (it has frame 0 only)");
  return true;
}

}  // namespace

SosDataset readDatasetOrBlenderRender(const fs::path& folder, SosReadTimes* times, std::int64_t frame) {
  if (isBlenderRenderFolder(folder, frame)) return importBlenderSos(folder, readBlenderRender(folder));
  return readSosDataset(folder, times, frame);
}

SosTexels readTexelsOrBlenderRender(const fs::path& folder, SosReadTimes* times, std::int64_t frame) {
  if (isBlenderRenderFolder(folder, frame)) return toSosTexels(importBlenderSos(folder, readBlenderRender(folder)));
  return readSosTexels(folder, times, frame);
}

}  // namespace sosvr
