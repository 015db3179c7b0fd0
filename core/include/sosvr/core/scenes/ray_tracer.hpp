#pragma once
// The CPU ray tracer of analytic scenes: SOS panoramas for any SosParams and size, and ground-truth eye views. Colour is
// supersampled (stratified) for anti-aliasing; stored distances are the exact hit distances of the pixel-centre rays.
#include <functional>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

struct TraceOptions {
  int samplesPerAxis = 2;  ///< n×n stratified colour samples per pixel (1: the pixel centre only)
  int threads = 0;         ///< 0: one per hardware thread
  std::function<void(double)> progress;  ///< finished fraction, from the calling thread
};

/// One panorama of the SOS: colour and distance along each pixel-centre ray from its origin A (+∞ for the background).
PanoramaImages tracePanorama(const Scene& scene, const SosParams& params, PanoramaId id, int width, int height,
                             const TraceOptions& options = {});

/// All four panoramas as a dataset (manifest filled with params, distance encoding and the scene's name).
SosDataset traceSos(const Scene& scene, const SosParams& params, int width, int height, const TraceOptions& options = {});

/// A ground-truth eye view: colour and Euclidean distance from the eye along each pixel-centre ray.
struct EyeView {
  ColorImage color;
  DepthImage distance;
};

EyeView traceEyeView(const Scene& scene, const EyeCamera& camera, const TraceOptions& options = {});

}  // namespace sosvr
