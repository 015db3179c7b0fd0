#pragma once
// What a command renders from: a dataset on disk (a sos.json folder, or a Blender render folder imported in
// memory) or one traced from a built-in scene, with the analytic scene that is its ground truth wherever it came
// from one. `render`, `view`, `xr`, `bench` and `analyze` open their input through this one function, as texels:
// what the GPU takes, read from 8-bit colour files without making linear floats.
#include <filesystem>
#include <optional>
#include <string>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

struct SosSourceRequest {
  std::filesystem::path folder;  ///< a dataset or Blender render folder; empty: trace `scene`
  std::string scene;             ///< the built-in scene to trace when there is no folder
  int width = 2048, height = 1024;  ///< the traced panoramas' size
  TraceOptions trace;               ///< tracing's samples and progress
  std::string needTruthFor;  ///< non-empty: a dataset without a built-in scene is an error saying it is needed for this
  SosReadTimes* times = nullptr;  ///< reading: the time of each phase
  std::int64_t frame = 0;         ///< a sequence's frame to read (a traced scene and a still have frame 0 only)
};

struct SosSource {
  SosTexels texels;
  std::optional<Scene> scene;  ///< the built-in scene it was made from (traced here, or named by sos.json's "scene")
  bool traced = false;
};

/// Throws sosvr::Error naming the folder for an unreadable dataset, an unknown scene, or a missing ground truth that
/// `needTruthFor` asks for: "<folder>: --gt needs a dataset made from a built-in scene (sos.json has no "scene")".
SosSource openSosSource(const SosSourceRequest& request);

}  // namespace sosvr
