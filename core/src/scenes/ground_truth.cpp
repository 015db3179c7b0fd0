#include "sosvr/core/scenes/ground_truth.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sosvr/core/data/frame_pattern.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {

namespace fs = std::filesystem;

std::filesystem::path groundTruthFolder(const std::filesystem::path& dataset, std::optional<std::int64_t> frame) {
  const std::filesystem::path folder = dataset / "ground_truth";
  return frame ? folder / framePatternName("%05d", *frame) : folder;
}

std::vector<TrajectorySample> nameViews(const std::vector<Pose>& poses) {
  std::vector<TrajectorySample> views;
  for (size_t k = 0; k < poses.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "view_%04zu", k);
    views.push_back({name, static_cast<double>(k) / 90.0, poses[k]});
  }
  return views;
}

void writeGroundTruthIndex(const fs::path& folder, const GroundTruthIndex& index, const std::string& source) {
  for (const auto& v : index.views)
    if (v.name.empty() || v.name.find_first_of("/\\") != std::string::npos || v.name[0] == '.')
      throw Error("ground truth: view name '" + v.name + "' is not a plain file name");
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error(folder.string() + ": cannot create folder: " + ec.message());
  const GroundTruthCamera& camera = index.camera;
  const double radToDeg = 180.0 / 3.14159265358979323846;
  const nlohmann::json cameraJson = {{"width", camera.width},
                                     {"height", camera.height},
                                     {"fov_deg",
                                      {camera.fov.angleLeft * radToDeg, camera.fov.angleRight * radToDeg,
                                       camera.fov.angleUp * radToDeg, camera.fov.angleDown * radToDeg}},
                                     {"scene", source}};
  std::ofstream cameraFile(folder / "camera.json");
  cameraFile << cameraJson.dump(2) << "\n";
  if (!cameraFile) throw Error((folder / "camera.json").string() + ": write failed");
  std::ofstream poses(folder / "poses.csv");
  poses << formatTrajectoryCsv(index.views, true);
  if (!poses) throw Error((folder / "poses.csv").string() + ": write failed");
}

void writeGroundTruthView(const fs::path& folder, const std::string& name, const EyeView& view) {
  writeColorImage(folder / (name + ".png"), view.color);
  writeFloatImage(folder / (name + "_distance.exr"), view.distance);
}

void writeGroundTruth(const fs::path& folder, const Scene& scene, const std::vector<TrajectorySample>& views,
                      const GroundTruthCamera& camera, const TraceOptions& options) {
  writeGroundTruthIndex(folder, {camera, views}, scene.name);
  for (size_t k = 0; k < views.size(); ++k) {
    EyeCamera eye{views[k].pose, camera.fov, camera.width, camera.height};
    TraceOptions part = options;
    if (options.progress)
      part.progress = [&, k](double f) { options.progress((static_cast<double>(k) + f) / static_cast<double>(views.size())); };
    writeGroundTruthView(folder, views[k].name, traceEyeView(scene, eye, part));
  }
}

GroundTruthCamera readGroundTruthCamera(const fs::path& file) {
  const auto bytes = readFileBytes(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(reinterpret_cast<const char*>(bytes.data()),
                              reinterpret_cast<const char*>(bytes.data()) + bytes.size());
    GroundTruthCamera c;
    c.width = j.at("width").get<int>();
    c.height = j.at("height").get<int>();
    const auto fov = j.at("fov_deg").get<std::vector<double>>();
    if (fov.size() != 4) throw Error("fov_deg needs 4 angles");
    const double degToRad = 3.14159265358979323846 / 180.0;
    c.fov = {fov[0] * degToRad, fov[1] * degToRad, fov[2] * degToRad, fov[3] * degToRad};
    c.fov.validate();
    if (c.width <= 0 || c.height <= 0) throw Error("size must be positive");
    return c;
  } catch (const std::exception& e) {
    throw Error(file.string() + ": " + e.what());
  }
}

GroundTruthIndex readGroundTruthIndex(const fs::path& folder) {
  GroundTruthIndex index;
  index.camera = readGroundTruthCamera(folder / "camera.json");
  const fs::path poses = folder / "poses.csv";
  index.views = parseTrajectoryCsv(readFileBytes(poses), poses.string());
  if (index.views.empty()) throw Error(poses.string() + ": no views");
  for (const auto& v : index.views)
    if (v.name.empty() || v.name.find_first_of("/\\") != std::string::npos || v.name[0] == '.')
      throw Error(poses.string() + ": view name '" + v.name + "' is not a plain file name (a name column is required)");
  return index;
}

EyeView readGroundTruthView(const fs::path& folder, const std::string& name, const GroundTruthCamera& camera) {
  EyeView view;
  const fs::path colorPath = folder / (name + ".png");
  view.color = toColorImage(decodeImage(readFileBytes(colorPath), colorPath.string()), colorPath.string());
  const fs::path depthPath = folder / (name + "_distance.exr");
  const DecodedImage depth = decodeImage(readFileBytes(depthPath), depthPath.string());
  if (depth.channels != 1) throw Error(depthPath.string() + ": distance needs 1 channel, found " + std::to_string(depth.channels));
  view.distance = DepthImage(depth.width, depth.height);
  view.distance.values = depth.samples;
  for (size_t i = 0; i < depth.samples.size(); ++i)
    if (!(depth.samples[i] > 0.0f))  // NaN, zero or negative: no distance
      throw Error(depthPath.string() + ": invalid distance " + std::to_string(depth.samples[i]) + " at pixel " +
                  std::to_string(i % static_cast<size_t>(depth.width)) + "," + std::to_string(i / static_cast<size_t>(depth.width)));
  auto requireCameraSize = [&](const fs::path& path, int w, int h) {
    if (w != camera.width || h != camera.height)
      throw Error(path.string() + ": " + std::to_string(w) + "x" + std::to_string(h) + " pixels, camera.json says " +
                  std::to_string(camera.width) + "x" + std::to_string(camera.height));
  };
  requireCameraSize(colorPath, view.color.width, view.color.height);
  requireCameraSize(depthPath, view.distance.width, view.distance.height);
  return view;
}

}  // namespace sosvr
