#pragma once
// One eye view rendered by the GLES renderer and compared with ground truth: the analytic scene's ray-traced view, or
// a stored one (imported from Blender, say).
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/scene.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

/// Renders `eye`, traces its ground truth with n×n samples per pixel, and returns PSNR, SSIM, the hole fraction and
/// the distance agreement.
ViewQuality evaluateView(SosRenderer& renderer, const Scene& scene, const EyeCamera& eye, const RenderSettings& settings,
                         int groundTruthSamples = 2);

/// As above against a given truth (colour and Euclidean distance from the eye, the size of `eye`).
ViewQuality evaluateView(SosRenderer& renderer, const EyeView& truth, const EyeCamera& eye, const RenderSettings& settings);

/// The same measures for the eye `renderer` rendered last, without rendering it again (`sosvr render --gt`, which
/// writes the image too): `rendered` is its colour (readColor), `holeFraction` its EyeStats'.
ViewQuality evaluateRenderedView(SosRenderer& renderer, const ColorImage& rendered, const EyeView& truth, double holeFraction);

}  // namespace sosvr::gles
