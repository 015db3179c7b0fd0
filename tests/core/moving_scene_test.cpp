// The built-in scenes in motion, the ground truth of moving sequences: the still scene at 0 s, a deterministic,
// bounded oscillation of the movable objects, a background and structure that never move, and nothing that comes
// near the rig.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"

namespace sosvr {
namespace {

using glm::dvec3;

// Where a shape stands: its centre, or a cylinder's base.
dvec3 placeOf(const Shape& shape) {
  if (const auto* s = std::get_if<Sphere>(&shape)) return s->centre;
  if (const auto* b = std::get_if<Box>(&shape)) return b->centre;
  if (const auto* c = std::get_if<Cylinder>(&shape)) return c->base;
  return std::get<Plane>(shape).point;
}

bool sameShape(const Shape& a, const Shape& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<Sphere>(&a)) return x->centre == std::get<Sphere>(b).centre && x->radius == std::get<Sphere>(b).radius;
  if (const auto* x = std::get_if<Box>(&a)) {
    const Box& y = std::get<Box>(b);
    return x->centre == y.centre && x->halfSize == y.halfSize && x->orientation == y.orientation;
  }
  if (const auto* x = std::get_if<Cylinder>(&a)) {
    const Cylinder& y = std::get<Cylinder>(b);
    return x->base == y.base && x->radius == y.radius && x->height == y.height;
  }
  return std::get<Plane>(a).point == std::get<Plane>(b).point && std::get<Plane>(a).normal == std::get<Plane>(b).normal;
}

// Structure: the planes and the walls, floors and ceilings (boxes at least 2 m across in two directions).
bool isStructure(const Shape& shape) {
  if (std::holds_alternative<Plane>(shape)) return true;
  const auto* b = std::get_if<Box>(&shape);
  if (!b) return false;
  const int wide = (b->halfSize.x >= 1.0) + (b->halfSize.y >= 1.0) + (b->halfSize.z >= 1.0);
  return wide >= 2;
}

// Times through two of the longest period (6 s), a 30 fps frame apart at the start.
std::vector<double> times() {
  std::vector<double> t = {0.0, 1.0 / 30.0, 2.0 / 30.0};
  for (double s = 0.25; s <= 12.0; s += 0.25) t.push_back(s);
  return t;
}

TEST(MovingScene, AtZeroSecondsEveryBuiltinSceneIsItsStill) {
  for (const auto& info : builtinScenes()) {
    const Scene still = makeBuiltinScene(info.name, 7), atZero = makeBuiltinScene(info.name, 7, 0.0);
    ASSERT_EQ(still.objects.size(), atZero.objects.size()) << info.name;
    for (size_t k = 0; k < still.objects.size(); ++k) EXPECT_TRUE(sameShape(still.objects[k].shape, atZero.objects[k].shape)) << info.name << " object " << k;
    EXPECT_FALSE(info.motion.empty()) << info.name << " documents no motion";
  }
}

TEST(MovingScene, ObjectsMoveByASeededBoundedOscillationAndTheStructureNever) {
  for (const auto& info : builtinScenes()) {
    const Scene still = makeBuiltinScene(info.name);
    size_t movers = 0;
    for (double t : times()) {
      const Scene moved = makeBuiltinScene(info.name, 1, t);
      const Scene again = makeBuiltinScene(info.name, 1, t);
      ASSERT_EQ(moved.objects.size(), still.objects.size());
      for (size_t k = 0; k < still.objects.size(); ++k) {
        const Shape& before = still.objects[k].shape;
        const Shape& now = moved.objects[k].shape;
        EXPECT_TRUE(sameShape(now, again.objects[k].shape)) << info.name << ": the motion is not deterministic";
        EXPECT_EQ(moved.objects[k].material, still.objects[k].material);
        if (isStructure(before)) {
          EXPECT_TRUE(sameShape(before, now)) << info.name << " object " << k << " is structure and moved at " << t << " s";
          continue;
        }
        // At most twice the largest amplitude (12 cm) from its place; a shape keeps its size.
        EXPECT_LE(glm::length(placeOf(now) - placeOf(before)), 0.24 + 1e-12) << info.name << " object " << k << " at " << t << " s";
        if (const auto* c = std::get_if<Cylinder>(&now)) {
          EXPECT_EQ(c->base.y, std::get<Cylinder>(before).base.y) << "a grounded cylinder left the ground";
          EXPECT_EQ(c->height, std::get<Cylinder>(before).height);
        }
        if (const auto* b = std::get_if<Box>(&now)) {
          EXPECT_EQ(b->halfSize, std::get<Box>(before).halfSize);
        }
        if (t == 0.5 && glm::length(placeOf(now) - placeOf(before)) > 0.01) ++movers;
      }
    }
    EXPECT_GT(movers, 0u) << info.name << ": nothing moved a centimetre in half a second";
  }
  // Another seed, another motion (and the same layout at 0 s, tested above).
  const Scene a = makeBuiltinScene("study", 1, 1.0), b = makeBuiltinScene("study", 2, 1.0);
  const Scene a0 = makeBuiltinScene("study", 1), b0 = makeBuiltinScene("study", 2);
  EXPECT_NE(glm::length(placeOf(a.objects[0].shape) - placeOf(a0.objects[0].shape)),
            glm::length(placeOf(b.objects[0].shape) - placeOf(b0.objects[0].shape)));
}

TEST(MovingScene, NothingComesNearerThanHalfAMetreToTheRigCentre) {
  constexpr int kAzimuths = 64, kElevations = 32;
  for (const auto& info : builtinScenes()) {
    double nearest = std::numeric_limits<double>::infinity();
    for (double t : times()) {
      const Scene scene = makeBuiltinScene(info.name, 1, t);
      for (int j = 0; j < kElevations; ++j)
        for (int i = 0; i < kAzimuths; ++i) {
          const double phi = std::numbers::pi * ((j + 0.5) / kElevations - 0.5), theta = 2.0 * std::numbers::pi * (i + 0.5) / kAzimuths;
          const dvec3 d(std::cos(phi) * std::sin(theta), std::sin(phi), -std::cos(phi) * std::cos(theta));
          if (const auto hit = scene.intersect(dvec3(0.0), d)) nearest = std::min(nearest, hit->t);
        }
    }
    // The rig is 0.2 m in radius and the head moves within it: at 0.5 m a surface is still outside the viewing volume.
    EXPECT_GT(nearest, 0.5) << info.name;
    std::printf("%-9s nearest surface over 12 s of motion: %.3f m\n", std::string(info.name).c_str(), nearest);
  }
}

TEST(MovingScene, ATimeThatIsNotFiniteIsRefused) {
  EXPECT_THROW(makeBuiltinScene("study", 1, std::numeric_limits<double>::quiet_NaN()), Error);
  EXPECT_THROW(makeBuiltinScene("room", 1, std::numeric_limits<double>::infinity()), Error);
}

}  // namespace
}  // namespace sosvr
