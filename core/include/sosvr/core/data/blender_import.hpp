#pragma once
// Blender Cycles renders of an SOS (tools/blender/render_sos.py) read into an SOS dataset and ground-truth views.
// Cycles' Z pass is not our depth: for its panoramic camera it is the distance |P − C| from the ring centre C (the
// camera location), for a perspective camera the depth along the view axis; where a ray hits nothing it writes 1e10.
#include <array>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/scenes/ground_truth.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"

namespace sosvr {

/// What blender_sos.json says: the SOS rendered, its files, and the perspective views rendered with it.
struct BlenderRender {
  SosParams params;  ///< profile `constant`, or `pole_merge` with its angles
  int width = 0;
  int height = 0;
  std::array<PanoramaFiles, 4> panoramas;  ///< kPanoramas order; multilayer EXRs (colour render, depth render)
  std::string viewLayer;                   ///< channel prefix: "<view layer>.Combined.R", "<view layer>.Depth.Z"
  double backgroundDepth = 1e10;           ///< Cycles' Z where a ray escapes: becomes +∞
  std::string blenderVersion;
  GroundTruthIndex views;                  ///< no views when none were rendered
  std::vector<PanoramaFiles> viewFiles;    ///< per view, in views.views order
};

/// Parses blender_sos.json (a pure function over bytes). Throws sosvr::Error naming `source` and the field for bad
/// JSON, a wrong format or version, missing or mistyped fields, file names leaving the folder, or invalid values.
BlenderRender parseBlenderRender(std::span<const std::byte> json, const std::string& source);

/// Cycles' panoramic Z → distance along each ray from its origin A: d = √(Z² − r(φ)²), since A − C ⟂ r̂ and
/// |A − C| = r(φ) for the row's elevation φ. Z ≥ background·(1 − 1e-6) becomes +∞. A Z not beyond r(φ) (a
/// surface touching the ray-origin ring, or float rounding there) is clamped to kMinImportedDistance and counted.
DepthImage panoramaDistanceFromCycles(const DepthImage& z, const SosParams& params, double backgroundDepth, size_t* clamped);

/// Cycles' perspective Z (along the view axis) → Euclidean distance from the eye, per pixel ray of `camera`.
DepthImage viewDistanceFromCycles(const DepthImage& z, const GroundTruthCamera& camera, double backgroundDepth);

/// The smallest distance an import writes (a dataset's depth must be positive).
inline constexpr float kMinImportedDistance = 1e-4f;

/// The SOS of a Blender render folder: reads blender_sos.json and the eight EXRs, converts depth, checks the
/// result as readSosDataset would. `clamped` (optional) receives the count of clamped depth samples.
SosDataset importBlenderSos(const std::filesystem::path& folder, const BlenderRender& render, size_t* clamped = nullptr);

/// One perspective view of a Blender render folder, colour linear and distance Euclidean from the eye.
EyeView importBlenderView(const std::filesystem::path& folder, const BlenderRender& render, size_t view);

/// Reads and parses `folder/blender_sos.json`.
BlenderRender readBlenderRender(const std::filesystem::path& folder);

/// A dataset folder (sos.json), or a Blender render folder (blender_sos.json, no sos.json) imported in memory, so
/// that `sosvr render --sos` takes render_sos.py's output directly. `times`: a dataset folder's read phases.
SosDataset readDatasetOrBlenderRender(const std::filesystem::path& folder, SosReadTimes* times = nullptr, std::int64_t frame = 0);
/// The same folder read for upload: readSosTexels, or the Blender render's import as texels.
SosTexels readTexelsOrBlenderRender(const std::filesystem::path& folder, SosReadTimes* times = nullptr, std::int64_t frame = 0);

}  // namespace sosvr
