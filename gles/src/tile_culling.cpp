#include "sosvr/gles/tile_culling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "sosvr/core/geometry/panorama_grid.hpp"

namespace sosvr::gles {

namespace {

struct Frustum {
  glm::dvec3 normals[5];  // inward, eye coordinates
};

Frustum makeFrustum(const EyeCamera& eye, double guardPixels) {
  double tl = std::tan(eye.fov.angleLeft), tr = std::tan(eye.fov.angleRight);
  double tu = std::tan(eye.fov.angleUp), td = std::tan(eye.fov.angleDown);
  const double gx = guardPixels / eye.width * (tr - tl), gy = guardPixels / eye.height * (tu - td);
  tl -= gx, tr += gx, tu += gy, td -= gy;
  return {{glm::normalize(glm::dvec3(1, 0, tl)), glm::normalize(glm::dvec3(-1, 0, -tr)), glm::normalize(glm::dvec3(0, -1, -tu)),
           glm::normalize(glm::dvec3(0, 1, td)), glm::dvec3(0, 0, -1)}};
}

bool sphereVisible(const Frustum& f, const glm::dvec3& centre, double radius) {
  for (const auto& n : f.normals)
    if (glm::dot(n, centre) < -radius) return false;
  return true;
}

}  // namespace

TileSelection selectTiles(const SosParams& params, PanoramaId id, const TileGrid& grid, int depthWidth, int depthHeight,
                          const EyeCamera& eye, double guardPixels, bool cullFrustum, bool skipFarField,
                          double farDistance, const std::function<bool(int)>& include) {
  TileSelection out;
  const Frustum frustum = makeFrustum(eye, guardPixels);
  const PanoramaGrid pano{depthWidth, depthHeight};
  const glm::dquat toEye = glm::conjugate(eye.pose.orientation);
  auto visible = [&](int tx, int ty, const DepthTile& tile) {
    if (!std::isfinite(tile.nearest)) {
      ++out.emptyTiles;
      return false;
    }
    if (skipFarField && tile.nearest > farDistance) {
      ++out.skippedFarField;
      return false;
    }
    if (!cullFrustum) return true;
    // Texel range of the tile (the samples it holds) and its angular extent.
    const double x0 = tx * kTileSize * grid.factor, x1 = std::min<double>((tx + 1) * kTileSize * grid.factor, depthWidth);
    const double y0 = ty * kTileSize * grid.factor, y1 = std::min<double>((ty + 1) * kTileSize * grid.factor, depthHeight);
    const double azimuth = pano.azimuth(0.5 * (x0 + x1)), elevation = pano.elevation(0.5 * (y0 + y1));
    const double halfAzimuth = std::numbers::pi * (x1 - x0) / depthWidth, halfElevation = 0.5 * std::numbers::pi * (y1 - y0) / depthHeight;
    const bool equator = pano.elevation(y0) > 0.0 && pano.elevation(y1) < 0.0;
    const double maxCos = equator ? 1.0 : std::max(std::cos(pano.elevation(y0)), std::cos(pano.elevation(y1)));
    // Any direction of the tile lies within `angle` of the central one; any point within `radius` of the centre.
    const double angle = halfAzimuth * maxCos + halfElevation;
    const double mid = 0.5 * (tile.nearest + tile.farthest);
    const glm::dvec3 centre = rayOrigin(params, id, azimuth, elevation) + mid * rayDirection(azimuth, elevation);
    // The rays' origins spread too: r(φ) falls with |φ| in every profile, so over the tile it lies between its values at
    // the tile's smallest and largest |φ|, and the horizontal direction it scales turns by at most halfAzimuth.
    const double e0 = std::abs(pano.elevation(y0)), e1 = std::abs(pano.elevation(y1));
    const double rMax = params.rayOriginRadius(equator ? 0.0 : std::min(e0, e1));
    const double rMin = params.rayOriginRadius(std::max(e0, e1));
    const double originSpread = (rMax - rMin) + rMax * std::min(halfAzimuth, 2.0);
    const double radius = originSpread + 0.5 * (tile.farthest - tile.nearest) + tile.farthest * std::min(angle, 2.0);
    if (!sphereVisible(frustum, toEye * (centre - eye.pose.position), radius)) {
      ++out.culledByFrustum;
      return false;
    }
    return true;
  };
  for (int ty = 0; ty < grid.tilesY; ++ty) {
    for (int tx = 0; tx < grid.tilesX; ++tx) {
      const int index = ty * grid.tilesX + tx;
      if (include && !include(index)) continue;
      if (!visible(tx, ty, grid.tiles[static_cast<size_t>(index)])) continue;
      ++out.drawnTiles;
      if (!out.runs.empty() && out.runs.back().first + out.runs.back().count == index) ++out.runs.back().count;
      else out.runs.push_back({index, 1});
    }
  }
  return out;
}

}  // namespace sosvr::gles
