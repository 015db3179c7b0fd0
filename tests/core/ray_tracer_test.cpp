// The ground-truth tracer: analytic hit distances, stored depths that land on surfaces, stars by direction only, and
// SOS panoramas that agree with eye views of the same Lambertian scene.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using glm::dvec3;
using test::kInf;

TraceOptions options(int samplesPerAxis, int threads = 0) {
  TraceOptions o;
  o.samplesPerAxis = samplesPerAxis;
  o.threads = threads;
  return o;
}

// Distance from a point to a shape's surface, written independently of the intersection code.
double surfaceDistance(const Shape& shape, const dvec3& p) {
  if (const auto* s = std::get_if<Sphere>(&shape)) return std::abs(glm::length(p - s->centre) - s->radius);
  if (const auto* pl = std::get_if<Plane>(&shape)) return std::abs(glm::dot(p - pl->point, pl->normal));
  if (const auto* b = std::get_if<Box>(&shape)) {
    const dvec3 q = glm::abs(glm::conjugate(b->orientation) * (p - b->centre)) - b->halfSize;
    const double outside = glm::length(glm::max(q, dvec3(0.0)));
    return outside > 0.0 ? outside : -std::max(q.x, std::max(q.y, q.z));
  }
  const auto& c = std::get<Cylinder>(shape);
  const dvec3 q = p - c.base;
  const double radial = std::hypot(q.x, q.z) - c.radius;
  const double axial = std::max(-q.y, q.y - c.height);
  if (radial > 0.0 || axial > 0.0) return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  return -std::max(radial, axial);
}

double nearestSurface(const Scene& scene, const dvec3& p) {
  double best = kInf;
  for (const auto& o : scene.objects) best = std::min(best, surfaceDistance(o.shape, p));
  return best;
}

TEST(RayTracer, SphereHitDistanceIsAnalytic) {
  Scene s;
  const int m = s.addMaterial({});
  s.add(Sphere{dvec3(0.3, -0.2, -4.0), 1.25}, m);
  s.build();
  const dvec3 toCentre = dvec3(0.3, -0.2, -4.0);
  double distance = 0.0;
  s.radiance(dvec3(0.0), glm::normalize(toCentre), &distance);
  EXPECT_NEAR(distance, glm::length(toCentre) - 1.25, 1e-12);
  // A grazing ray at perpendicular offset b hits at √(D² − b²) − √(r² − b²) … here checked via the chord formula.
  const dvec3 dir = glm::normalize(dvec3(0.3 + 1.0, -0.2, -4.0));
  s.radiance(dvec3(0.0), dir, &distance);
  const double along = glm::dot(toCentre, dir), b2 = glm::dot(toCentre, toCentre) - along * along;
  EXPECT_NEAR(distance, along - std::sqrt(1.25 * 1.25 - b2), 1e-12);
  s.radiance(dvec3(0.0), dvec3(0, 0, 1), &distance);
  EXPECT_TRUE(std::isinf(distance));
}

class EveryScene : public testing::TestWithParam<std::string> {};

TEST_P(EveryScene, StoredDepthPutsEveryPanoramaPixelOnTheSurfaceItHit) {
  const Scene scene = makeBuiltinScene(GetParam());
  const SosParams params;
  for (PanoramaId id : {kPanoramas[0], kPanoramas[3]}) {
    const PanoramaImages p = tracePanorama(scene, params, id, 96, 48, options(1));
    const PanoramaGrid grid{96, 48};
    int finite = 0;
    for (int i = 0; i < 48; ++i) {
      for (int j = 0; j < 96; ++j) {
        const double d = p.depth.at(j, i);
        if (std::isinf(d)) continue;
        ++finite;
        const double az = grid.azimuth(j + 0.5), el = grid.elevation(i + 0.5);
        const dvec3 point = rayOrigin(params, id, az, el) + d * rayDirection(az, el);
        // Depth is stored as float32: 1.2e-7 relative.
        EXPECT_LT(nearestSurface(scene, point), 2e-7 * d + 1e-9) << GetParam() << " pixel " << j << "," << i;
      }
    }
    EXPECT_GT(finite, 0);
  }
}

TEST_P(EveryScene, KeepsTheViewingVolumeClear) {
  // Eyes move within the SOS cylinder and somewhat beyond (head90): nothing may sit within half a meter of the origin.
  const Scene scene = makeBuiltinScene(GetParam());
  const PanoramaImages p = tracePanorama(scene, SosParams{}, kPanoramas[1], 128, 64, options(1));
  EXPECT_GT(*std::min_element(p.depth.values.begin(), p.depth.values.end()), 0.5f);
}

TEST_P(EveryScene, IsDeterministicForASeedAndAcrossThreadCounts) {
  const Scene a = makeBuiltinScene(GetParam(), 5), b = makeBuiltinScene(GetParam(), 5);
  const auto pa = tracePanorama(a, SosParams{}, kPanoramas[2], 64, 32, options(2, 1));
  const auto pb = tracePanorama(b, SosParams{}, kPanoramas[2], 64, 32, options(2, 2));
  EXPECT_EQ(pa.color.rgb, pb.color.rgb);
  EXPECT_EQ(pa.depth.values, pb.depth.values);
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryScene,
                         testing::Values("study", "specular", "room", "outdoor", "corridor", "thin"));

TEST(RayTracer, SixScenesWithStudyAsDefault) {
  ASSERT_EQ(builtinScenes().size(), 6u);
  EXPECT_EQ(builtinScenes()[0].name, "study");
  EXPECT_THROW(makeBuiltinScene("moon"), Error);
  // The study scene: many equal cubes 1–4 m away (Fig. 1).
  const Scene study = makeBuiltinScene("study");
  EXPECT_GE(study.objects.size(), 100u);
  for (const auto& o : study.objects) {
    const auto& box = std::get<Box>(o.shape);
    EXPECT_EQ(box.halfSize, dvec3(0.15));
    EXPECT_GE(glm::length(box.centre), 1.0);
    EXPECT_LE(glm::length(box.centre), 4.0);
  }
  // Another seed, another layout.
  EXPECT_NE(std::get<Box>(makeBuiltinScene("study", 2).objects[0].shape).centre, std::get<Box>(study.objects[0].shape).centre);
}

TEST(RayTracer, StarsAreDirectionOnly) {
  Scene empty;
  empty.background = Background::Stars;
  empty.build();
  // Every panorama of an empty star scene is the same image, whatever the ray origins.
  const auto a = tracePanorama(empty, SosParams{}, kPanoramas[0], 128, 64, options(1));
  const auto b = tracePanorama(empty, SosParams{}, kPanoramas[3], 128, 64, options(1));
  EXPECT_EQ(a.color.rgb, b.color.rgb);
  for (float d : a.depth.values) EXPECT_TRUE(std::isinf(d));
  const dvec3 dir = glm::normalize(dvec3(0.3, 0.2, -1.0));
  EXPECT_EQ(empty.radiance(dvec3(0.0), dir), empty.radiance(dvec3(100.0, -3.0, 7.0), dir));
  // And there are stars: some pixels much brighter than the nebula.
  EXPECT_GT(*std::max_element(a.color.rgb.begin(), a.color.rgb.end()), 0.3f);
}

TEST(RayTracer, LambertianColourDoesNotDependOnTheViewingRaySpecularDoes) {
  const Scene scene = makeBuiltinScene("specular");
  const dvec3 floorPoint(0.7, -0.9, -1.6);   // on the checker floor
  const dvec3 spherePoint(0.0, -0.15, -0.75);  // front of the shiny sphere (centre −1.1, radius 0.35)
  auto seenFrom = [&](const dvec3& eye, const dvec3& p) { return scene.radiance(eye, glm::normalize(p - eye)); };
  const dvec3 e1(0.0), e2(0.15, 0.08, 0.1);
  EXPECT_LT(glm::length(seenFrom(e1, floorPoint) - seenFrom(e2, floorPoint)), 1e-9);
  EXPECT_GT(glm::length(seenFrom(e1, spherePoint) - seenFrom(e2, spherePoint)), 1e-3);
}

// The point an SOS pixel records, looked at from an eye: where the eye sees that same point (not occluded), the eye
// view's colour must equal the panorama's, because Lambertian shading depends on the point alone.
TEST(RayTracer, SosPanoramasAgreeWithEyeViewsOfALambertianScene) {
  const Scene scene = makeBuiltinScene("study");
  const SosParams params;
  const PanoramaGrid grid{256, 128};
  const PanoramaId id = kPanoramas[1];
  const PanoramaImages pano = tracePanorama(scene, params, id, grid.width, grid.height, options(1));
  EyeCamera eye{Pose{dvec3(0.05, -0.03, 0.08), glm::angleAxis(0.4, dvec3(0, 1, 0))}, Fov::symmetricDegrees(100, 100), 200,
                200};
  const EyeView view = traceEyeView(scene, eye, options(1));
  int compared = 0, exactAgree = 0;
  std::vector<double> imageDiffs;
  for (int i = 0; i < grid.height; ++i) {
    for (int j = 0; j < grid.width; ++j) {
      const double d = pano.depth.at(j, i);
      if (std::isinf(d)) continue;
      const double az = grid.azimuth(j + 0.5), el = grid.elevation(i + 0.5);
      const dvec3 p = rayOrigin(params, id, az, el) + d * rayDirection(az, el);
      const auto proj = eye.project(HomogeneousPoint::finite(p));
      if (!proj || proj->x < 1 || proj->y < 1 || proj->x > eye.width - 1 || proj->y > eye.height - 1) continue;
      // Visible from the eye: the eye's own ray towards p stops at p.
      double seen = 0.0;
      const dvec3 toP = glm::normalize(p - eye.pose.position);
      const dvec3 exact = scene.radiance(eye.pose.position, toP, &seen);
      if (std::abs(seen - proj->distance) > 1e-4 * proj->distance) continue;
      ++compared;
      const dvec3 fromPano(pano.color.at(j, i));
      exactAgree += glm::length(exact - fromPano) < 1e-5;  // float32 storage of the panorama colour
      const int u = static_cast<int>(proj->x), v = static_cast<int>(proj->y);
      if (std::abs(view.distance.at(u, v) - proj->distance) < 0.01 * proj->distance)
        imageDiffs.push_back(glm::length(dvec3(view.color.at(u, v)) - fromPano));
    }
  }
  ASSERT_GT(compared, 1000);
  // Shadows and shading are functions of the point: the same point has the same colour from anywhere (a shadow-ray
  // epsilon can flip a handful of grazing points).
  EXPECT_GT(exactAgree, compared * 0.995) << exactAgree << " of " << compared;
  // Image level: the eye pixel nearest the projection samples a point up to half a pixel away, so textures differ
  // there; the median stays small.
  std::sort(imageDiffs.begin(), imageDiffs.end());
  EXPECT_LT(imageDiffs[imageDiffs.size() / 2], 0.05);
}

}  // namespace
}  // namespace sosvr
