#pragma once
// What `sosvr analyze` scores the knob sweep against, on which views: truth traced from the dataset's built-in scene
// (views inside the volume), the dataset's stored ground truth (make-scene --gt-*, import-blender: each view at its
// own pose, size and FOV, as `eval --sos` scores them), or, where there is no truth at all, the renderer's own best
// effort, the quality preset's render of views inside the volume: a loss against that is a loss against what the
// renderer can do, not against the scene.
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/scenes/scene.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

enum class ReferenceKind { Scene, Stored, Quality };
/// "scene", "stored", "quality": the values of analyze's --reference.
std::string_view referenceKindName(ReferenceKind kind);

struct ReferenceViews {
  ReferenceKind kind = ReferenceKind::Scene;
  std::vector<EyeCamera> eyes;
  std::vector<ColorImage> truths;  ///< eye i's linear colour to score against
};

/// Each eye traced from `scene` at 2×2 samples per pixel; `progress` gets the finished fraction.
ReferenceViews tracedReference(const Scene& scene, const std::vector<EyeCamera>& eyes, const std::function<void(double)>& progress = {});

/// At most `maxViews` of the views stored in `groundTruthFolder` (poses.csv's order, evenly spaced through it when
/// there are more). Throws sosvr::Error naming the file when the folder or a view cannot be read.
ReferenceViews storedReference(const std::filesystem::path& groundTruthFolder, int maxViews);

/// Each eye rendered with the quality preset (the renderer's dataset must hold a colour mip chain, which the preset's
/// footprint lookup reads).
ReferenceViews qualityReference(SosRenderer& renderer, const std::vector<EyeCamera>& eyes);

}  // namespace sosvr::gles
