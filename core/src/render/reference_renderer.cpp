#include "sosvr/core/render/reference_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/panorama_sampling.hpp"
#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/render/depth_edges.hpp"
#include "sosvr/core/render/hole_fill.hpp"

namespace sosvr {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Buffer {
  int width = 0, height = 0;
  std::vector<double> v;
  Buffer(int w, int h, double fill) : width(w), height(h), v(static_cast<size_t>(w) * h, fill) {}
  double& at(int x, int y) { return v[static_cast<size_t>(y) * width + x]; }
  double at(int x, int y) const { return v[static_cast<size_t>(y) * width + x]; }
};

// 1a: forward depth warp of one panorama into the binned target, nearest distance kept. The target has a guard band
// of `guard` pixels on every side, so splats centred just outside the image still reach it; a point centred beyond
// the band is dropped whole, which changes no pixel read (splatGuardPixels). With edge density full, the samples of the
// downsampled grid whose block holds a depth edge are splatted at every texel of the block instead.
Buffer splat(const SosDataset& dataset, int k, const EyeCamera& binned, const RenderSettings& s, double farDistance, int guard) {
  const SosParams& params = dataset.manifest.params;
  const PanoramaId id = kPanoramas[static_cast<size_t>(k)];
  const DepthImage& depth = dataset.panoramas[static_cast<size_t>(k)].depth;
  const PanoramaGrid grid{depth.width, depth.height};
  const double tl = std::tan(binned.fov.angleLeft), tr = std::tan(binned.fov.angleRight);
  const double pixelsPerTangent = binned.width / (tr - tl);
  Buffer out(binned.width + 2 * guard, binned.height + 2 * guard, kInf);
  forEachSplatSample(depth, s.depthDownsample, s.edgeDensity, [&](int x, int y, int factor) {
    const double d = depth.at(x, y);
    if (!std::isfinite(d) || (s.skipFarField && d > farDistance)) return;
    const double az = grid.azimuth(x + 0.5), el = grid.elevation(y + 0.5);
    const auto p = binned.project(forwardMap(params, id, az, el, 1.0 / d));
    if (!p) return;
    const double xn = tl + p->x / binned.width * (tr - tl);
    const double yn = std::tan(binned.fov.angleUp) - p->y / binned.height * (std::tan(binned.fov.angleUp) - std::tan(binned.fov.angleDown));
    const int size = splatPointSize(depthSampleAngle(depth.width, depth.height, el, factor), d, p->distance, xn, yn,
                                    pixelsPerTangent, s.maxPointSize);
    // GL point rasterization: the pixels whose centres lie inside the size×size square around the point.
    const double gx = p->x + guard, gy = p->y + guard;
    if (gx < 0.0 || gy < 0.0 || gx > out.width || gy > out.height) return;  // centre outside the target: dropped
    const int x0 = static_cast<int>(std::ceil(gx - 0.5 * size - 0.5)), y0 = static_cast<int>(std::ceil(gy - 0.5 * size - 0.5));
    for (int py = std::max(y0, 0); py < std::min(y0 + size, out.height); ++py)
      for (int px = std::max(x0, 0); px < std::min(x0 + size, out.width); ++px) out.at(px, py) = std::min(out.at(px, py), p->distance);
  });
  return out;
}

// 1b: separable min (or max) filter of radius r; pixels outside the image are ignored.
Buffer filter1d(const Buffer& in, int r, bool horizontal, bool takeMin) {
  Buffer out(in.width, in.height, 0.0);
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      double best = takeMin ? kInf : -kInf;
      for (int o = -r; o <= r; ++o) {
        const int sx = horizontal ? x + o : x, sy = horizontal ? y : y + o;
        if (sx < 0 || sy < 0 || sx >= in.width || sy >= in.height) continue;
        best = takeMin ? std::min(best, in.at(sx, sy)) : std::max(best, in.at(sx, sy));
      }
      out.at(x, y) = best;
    }
  }
  return out;
}

Buffer closing(const Buffer& in, int r) {
  if (r == 0) return in;
  return filter1d(filter1d(filter1d(filter1d(in, r, true, true), r, false, true), r, true, false), r, false, false);
}

// From the binned target (past its guard band) to eye pixels: the nearest of each b×b block.
Buffer reduceMin(const Buffer& in, int b, int w, int h, int guard) {
  Buffer out(w, h, kInf);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int dy = 0; dy < b; ++dy)
        for (int dx = 0; dx < b; ++dx) out.at(x, y) = std::min(out.at(x, y), in.at(x * b + dx + guard, y * b + dy + guard));
  return out;
}

struct Candidate {
  double t;
  glm::dvec3 color;
  glm::dvec3 origin;
  bool clean = false;  // far field whose whole 2×2 depth footprint is far: no occluder edge in its colour
};

}  // namespace

EyeCamera scaledEye(const EyeCamera& eye, double eyeScale) {
  EyeCamera s = eye;
  s.width = std::max(1, static_cast<int>(std::lround(eye.width * eyeScale)));
  s.height = std::max(1, static_cast<int>(std::lround(eye.height * eyeScale)));
  return s;
}

RenderedEye renderReference(const SosDataset& dataset, const EyeCamera& outputEye, const RenderSettings& s) {
  s.validate();
  // A footprint lookup takes its level from screen-space derivatives (a 2 x 2 quad's), which a per-pixel reference
  // does not have; its effect is measured against ground truth instead.
  if (s.footprint != Footprint::Off)
    throw Error("the CPU reference reads level 0 only: footprint " + std::string(footprintName(s.footprint)) + " is GLES-only");
  const SosParams& params = dataset.manifest.params;
  const EyeCamera eye = scaledEye(outputEye, s.eyeScale);
  const int b = s.binFactor();
  EyeCamera binned = eye;
  binned.width *= b;
  binned.height *= b;
  const double farDistance = farFieldDistance(params, eye);
  const std::vector<int> chosen = selectHypotheses(params, eye.pose, s.hypotheses);
  const int guard = splatGuardPixels(s.maxPointSize, s.closingRadius);

  std::vector<Buffer> hypotheses;
  for (int k : chosen)
    hypotheses.push_back(reduceMin(closing(splat(dataset, k, binned, s, farDistance, guard), s.closingRadius), b, eye.width,
                                   eye.height, guard));

  RenderedEye out{ColorImage(eye.width, eye.height), DepthImage(eye.width, eye.height),
                  std::vector<std::uint8_t>(static_cast<size_t>(eye.width) * eye.height, 0), 0.0};
  size_t holeCount = 0;
  for (int v = 0; v < eye.height; ++v) {
    for (int u = 0; u < eye.width; ++u) {
      const glm::dvec3 ray = eye.pixelRay(u, v);
      std::vector<Candidate> finite, far;
      for (size_t h = 0; h < chosen.size(); ++h) {
        const int k = chosen[h];
        const PanoramaId id = kPanoramas[static_cast<size_t>(k)];
        const auto& pano = dataset.panoramas[static_cast<size_t>(k)];
        const PanoramaGrid colorGrid{pano.color.width, pano.color.height};
        double t = hypotheses[h].at(u, v);
        if (std::isfinite(t)) {
          auto sample = inverseMap(params, id, HomogeneousPoint::finite(eye.pose.position + t * ray));
          if (!sample) continue;
          // Move t onto the panorama's own depth surface: the splat carried its centre's distance across its whole
          // footprint. Each step reads the depth where the current point maps and projects that point onto the ray.
          const PanoramaGrid depthGrid{pano.depth.width, pano.depth.height};
          for (int i = 0; i < s.refineIterations; ++i) {
            const double d = interpolatedDepth(pano.depth, depthGrid.columnOf(sample->azimuth), depthGrid.rowOf(sample->elevation), s.depthTolerance);
            if (!std::isfinite(d)) break;
            const glm::dvec3 q = rayOrigin(params, id, sample->azimuth, sample->elevation) + d * rayDirection(sample->azimuth, sample->elevation);
            const double refined = glm::dot(q - eye.pose.position, ray);
            if (!(refined > 0.0) || std::abs(refined - t) > s.depthTolerance * t) break;  // another surface: keep t
            const auto next = inverseMap(params, id, HomogeneousPoint::finite(eye.pose.position + refined * ray));
            if (!next) break;
            t = refined;
            sample = next;
          }
          finite.push_back({t, sampleColor(pano.color, colorGrid.columnOf(sample->azimuth), colorGrid.rowOf(sample->elevation), s.filter),
                            rayOrigin(params, id, sample->azimuth, sample->elevation)});
        } else {
          // Empty here: far field only where this panorama's own depth in that direction is far too.
          const double az = std::atan2(ray.x, -ray.z), el = std::atan2(ray.y, std::hypot(ray.x, ray.z));
          const PanoramaGrid depthGrid{pano.depth.width, pano.depth.height};
          auto isFar = [&](double d) { return std::isinf(d) || (s.skipFarField && d > farDistance); };
          const double dx = depthGrid.columnOf(az), dy = depthGrid.rowOf(el);
          if (isFar(nearestDepth(pano.depth, dx, dy))) {
            bool clean = true;
            for (int oy = 0; oy < 2; ++oy)
              for (int ox = 0; ox < 2; ++ox) clean = clean && isFar(nearestDepth(pano.depth, std::floor(dx - 0.5) + ox + 0.5, std::floor(dy - 0.5) + oy + 0.5));
            far.push_back({kInf, sampleColor(pano.color, colorGrid.columnOf(az), colorGrid.rowOf(el), s.filter),
                           rayOrigin(params, id, az, el), clean});
          }
        }
      }
      // Far-field candidates away from any occluder's edge win over those next to one.
      if (std::any_of(far.begin(), far.end(), [](const Candidate& c) { return c.clean; }))
        std::erase_if(far, [](const Candidate& c) { return !c.clean; });
      std::vector<Candidate>& pool = finite.empty() ? far : finite;
      const size_t i = static_cast<size_t>(v) * eye.width + u;
      if (pool.empty()) {
        out.holes[i] = 1;
        ++holeCount;
        out.distance.values[i] = static_cast<float>(kInf);
        continue;
      }
      double nearest = kInf;
      for (const auto& c : pool) nearest = std::min(nearest, c.t);
      auto blends = [&](const Candidate& c) { return !std::isfinite(nearest) || c.t <= nearest * (1.0 + s.depthTolerance); };
      // Softmax of −β·|eye − A_k|, shifted by the smallest distance so no weight underflows.
      double closest = kInf;
      for (const auto& c : pool)
        if (blends(c)) closest = std::min(closest, glm::length(eye.pose.position - c.origin));
      glm::dvec3 sum(0.0);
      double weights = 0.0;
      for (const auto& c : pool) {
        if (!blends(c)) continue;
        const double w = std::exp(-s.beta * (glm::length(eye.pose.position - c.origin) - closest));
        sum += w * c.color;
        weights += w;
      }
      out.color.set(u, v, glm::vec3(sum / weights));
      out.distance.values[i] = static_cast<float>(nearest);
    }
  }
  out.holeFraction = static_cast<double>(holeCount) / static_cast<double>(out.holes.size());
  // A supersampled eye keeps its holes: reduceSupersampled fills them at the output size, as the renderer does.
  if (s.holeFill && holeCount > 0 && s.eyeScale <= 1.0) fillHoles(out.color, out.holes, out.distance, s.holeFillFrom);
  return out;
}

}  // namespace sosvr
