#pragma once
// Ground-truth eye views, written next to an SOS dataset: `ground_truth/poses.csv` (name + eye pose per view, the
// trajectory columns), `camera.json` (size, field of view, where the truth came from) and per view `<name>.png`
// (colour) and `<name>_distance.exr` (Euclidean distance from the eye, +inf for the background). The views are traced
// from a built-in scene or imported from another renderer (Blender).
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

/// The eye camera shared by all ground-truth views (its pose is replaced per view).
struct GroundTruthCamera {
  Fov fov = Fov::symmetricDegrees(100.0, 110.0);
  int width = 1344;
  int height = 1600;
};

/// A set of ground-truth views: the camera and the named eye poses.
struct GroundTruthIndex {
  GroundTruthCamera camera;
  std::vector<TrajectorySample> views;
};

/// Where a dataset keeps its ground truth: `dataset`/ground_truth for a still, and `dataset`/ground_truth/00042 for
/// frame 42 of a sequence (each frame's folder a ground-truth folder of its own).
std::filesystem::path groundTruthFolder(const std::filesystem::path& dataset, std::optional<std::int64_t> frame = std::nullopt);

/// Names views view_0000, view_0001, … where a sample has no name, and times them 1/90 s apart where t is unset.
std::vector<TrajectorySample> nameViews(const std::vector<Pose>& poses);

/// Traces every view into `folder` (created; the caller owns atomicity, e.g. a StagingDirectory). `progress` gets the
/// finished fraction of all views.
void writeGroundTruth(const std::filesystem::path& folder, const Scene& scene, const std::vector<TrajectorySample>& views,
                      const GroundTruthCamera& camera, const TraceOptions& options);

/// Writes camera.json (with `source`, e.g. the scene's name or "blender") and poses.csv into `folder` (created). Throws
/// sosvr::Error for a view name that is not a plain file name.
void writeGroundTruthIndex(const std::filesystem::path& folder, const GroundTruthIndex& index, const std::string& source);

/// Writes one view's colour and distance into `folder`.
void writeGroundTruthView(const std::filesystem::path& folder, const std::string& name, const EyeView& view);

/// Reads `ground_truth/camera.json`; throws sosvr::Error naming the file on any problem.
GroundTruthCamera readGroundTruthCamera(const std::filesystem::path& file);

/// Reads camera.json and poses.csv of a ground-truth folder; throws sosvr::Error naming the file on any problem.
GroundTruthIndex readGroundTruthIndex(const std::filesystem::path& folder);

/// Reads one view; throws sosvr::Error naming the file when it is missing, unreadable or not the camera's size.
EyeView readGroundTruthView(const std::filesystem::path& folder, const std::string& name, const GroundTruthCamera& camera);

}  // namespace sosvr
