#pragma once
// One eye view rendered by the GLES renderer and compared with the analytic scene's ray-traced ground truth.
#include "sosvr/core/eye_camera.hpp"
#include "sosvr/core/quality_summary.hpp"
#include "sosvr/core/render_settings.hpp"
#include "sosvr/core/scene.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

/// Renders `eye`, traces its ground truth with n×n samples per pixel, and returns PSNR, SSIM and the hole fraction.
ViewQuality evaluateView(SosRenderer& renderer, const Scene& scene, const EyeCamera& eye, const RenderSettings& settings,
                         int groundTruthSamples = 2);

}  // namespace sosvr::gles
