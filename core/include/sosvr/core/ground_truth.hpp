#pragma once
// Ground-truth eye views of an analytic scene, written next to its SOS dataset: `ground_truth/poses.csv` (name + eye
// pose per view, the trajectory columns), `camera.json` (size and field of view) and per view `<name>.png` (colour)
// and `<name>_distance.exr` (Euclidean distance from the eye, +inf for the background).
#include <filesystem>
#include <functional>
#include <vector>

#include "sosvr/core/eye_camera.hpp"
#include "sosvr/core/ray_tracer.hpp"
#include "sosvr/core/scene.hpp"
#include "sosvr/core/trajectory.hpp"

namespace sosvr {

/// The eye camera shared by all ground-truth views (its pose is replaced per view).
struct GroundTruthCamera {
  Fov fov = Fov::symmetricDegrees(100.0, 110.0);
  int width = 1344;
  int height = 1600;
};

/// Names views view_0000, view_0001, … where a sample has no name, and times them 1/90 s apart where t is unset.
std::vector<TrajectorySample> nameViews(const std::vector<Pose>& poses);

/// Traces every view into `folder` (created; the caller owns atomicity, e.g. a StagingDirectory). `progress` gets the
/// finished fraction of all views.
void writeGroundTruth(const std::filesystem::path& folder, const Scene& scene, const std::vector<TrajectorySample>& views,
                      const GroundTruthCamera& camera, const TraceOptions& options);

/// Reads `ground_truth/camera.json`; throws sosvr::Error naming the file on any problem.
GroundTruthCamera readGroundTruthCamera(const std::filesystem::path& file);

}  // namespace sosvr
