#include "sosvr/core/scenes/builtin_scenes.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <glm/geometric.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  dvec3 color(double lo = 0.15, double hi = 0.9) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  dvec3 direction() {  // uniform on the sphere
    const double z = uniform(-1.0, 1.0), a = uniform(-kPi, kPi), r = std::sqrt(1.0 - z * z);
    return {r * std::cos(a), z, r * std::sin(a)};
  }
  dvec3 horizontal() {  // uniform on the horizontal circle
    const double a = uniform(-kPi, kPi);
    return {std::cos(a), 0.0, std::sin(a)};
  }
  // Draws that feed one call or operator are each their own statement: C++ leaves the order of a call's arguments
  // and of an operator's operands unspecified (gcc and clang differ), so the scene would depend on the compiler. The
  // order kept is the one gcc built the scenes with, so that every figure measured on them stands.
  glm::dquat rotation() {
    const double z = uniform(-1, 1), y = uniform(-1, 1), x = uniform(-1, 1), w = uniform(-1, 1);
    return glm::normalize(glm::dquat(w, x, y, z));
  }

 private:
  std::mt19937_64 engine_;
};

// The objects of a moving scene that move, as rigid groups: objects [first, last) of the scene, standing on the
// ground (they slide horizontally) or floating (they drift in any direction).
struct MotionGroup {
  size_t first = 0, last = 0;
  bool grounded = false;
};
using MotionGroups = std::vector<MotionGroup>;

// Marks the objects added since `first` as one group.
void moves(const Scene& s, MotionGroups& groups, size_t first, bool grounded) { groups.push_back({first, s.objects.size(), grounded}); }
constexpr bool kGrounded = true, kFloating = false;

// Rotation about the vertical axis through a box's centre; spheres and cylinders (textured about their centre, axis
// vertical) look the same turned, so only their place moves.
Shape moved(const Shape& shape, const dvec3& offset, double yaw) {
  if (const auto* b = std::get_if<Box>(&shape)) return Box{b->centre + offset, b->halfSize, glm::angleAxis(yaw, dvec3(0, 1, 0)) * b->orientation};
  if (const auto* s = std::get_if<Sphere>(&shape)) return Sphere{s->centre + offset, s->radius};
  if (const auto* c = std::get_if<Cylinder>(&shape)) return Cylinder{c->base + offset, c->radius, c->height};
  throw Error("a plane cannot move");  // the scenes never group one: planes are the fixed background
}

// Each group's seeded oscillation (docs/sequences.md, "Moving scenes"): period 3–6 s; a translation of amplitude
// 3–12 cm along a random direction (horizontal when grounded); a group of one object also turns about its vertical
// axis by up to 10–30°. Both as a·(sin(2πt/T + φ) − sin φ), so 0 s is the still scene and no centre strays more than
// twice the amplitude from its place. The layout's own random numbers are untouched: a seed lays out the same scene.
void applyMotion(Scene& scene, const MotionGroups& groups, std::uint64_t seed, double seconds) {
  if (seconds == 0.0) return;
  for (size_t g = 0; g < groups.size(); ++g) {
    Rng rng(seed * 0x9E3779B97F4A7C15ull + 0xD1B54A32D192ED03ull * (g + 1));
    const double omega = 2.0 * kPi / rng.uniform(3.0, 6.0);
    const dvec3 direction = groups[g].grounded ? rng.horizontal() : rng.direction();
    const double amplitude = rng.uniform(0.03, 0.12), phase = rng.uniform(-kPi, kPi);
    const double turn = rng.uniform(10.0, 30.0) * kPi / 180.0, turnPhase = rng.uniform(-kPi, kPi);
    const auto wave = [&](double a, double p) { return a * (std::sin(omega * seconds + p) - std::sin(p)); };
    const dvec3 offset = wave(amplitude, phase) * direction;
    const double yaw = groups[g].last - groups[g].first == 1 ? wave(turn, turnPhase) : 0.0;
    for (size_t k = groups[g].first; k < groups[g].last; ++k) scene.objects[k].shape = moved(scene.objects[k].shape, offset, yaw);
  }
}

Material lambert(Texture::Kind kind, dvec3 a, dvec3 b, double scale) { return Material{{kind, a, b, scale}, dvec3(0.0), 1.0}; }

// A box from its corner ranges (axis-aligned).
Box slab(dvec3 lo, dvec3 hi) { return Box{0.5 * (lo + hi), 0.5 * (hi - lo), glm::dquat(1, 0, 0, 0)}; }

// The paper's test scene (Fig. 1): equal cubes floating 1–4 m away against stars at infinity.
Scene study(std::uint64_t seed, MotionGroups& groups) {
  Scene s;
  s.background = Background::Stars;
  s.ambient = dvec3(0.45);
  Rng rng(seed);
  std::vector<dvec3> centres;
  while (centres.size() < 150) {
    const double distance = rng.uniform(1.0, 4.0);
    const dvec3 c = rng.direction() * distance;
    bool clear = true;
    for (const dvec3& o : centres) clear = clear && glm::length(c - o) > 0.5;  // no two cubes intersect
    if (!clear) continue;
    centres.push_back(c);
    const auto kind = rng.uniform(0, 1) < 0.5 ? Texture::Kind::Checker : Texture::Kind::Noise;
    const dvec3 second = rng.color(), first = rng.color();
    const int m = s.addMaterial(lambert(kind, first, second, kind == Texture::Kind::Checker ? 0.06 : 0.08));
    s.add(Box{c, dvec3(0.15), rng.rotation()}, m);
    moves(s, groups, s.objects.size() - 1, kFloating);
  }
  return s;
}

// A shiny sphere near the viewer (the paper's Fig. 9): its highlight and reflections move with the eye.
Scene specular(std::uint64_t seed, MotionGroups& groups) {
  Scene s;
  s.background = Background::Sky;
  Rng rng(seed);
  Material shiny = lambert(Texture::Kind::Noise, dvec3(0.35, 0.05, 0.05), dvec3(0.6, 0.15, 0.1), 0.1);
  shiny.specular = dvec3(0.8);
  shiny.shininess = 80.0;
  s.add(Sphere{dvec3(0.0, -0.15, -1.1), 0.35}, s.addMaterial(shiny));
  moves(s, groups, s.objects.size() - 1, kFloating);
  Material chrome = lambert(Texture::Kind::Solid, dvec3(0.05), dvec3(0.05), 1.0);
  chrome.specular = dvec3(0.9);
  chrome.shininess = 200.0;
  s.add(Sphere{dvec3(0.9, -0.5, 0.6), 0.25}, s.addMaterial(chrome));
  moves(s, groups, s.objects.size() - 1, kFloating);
  s.add(Plane{dvec3(0.0, -0.9, 0.0), dvec3(0, 1, 0)},
        s.addMaterial(lambert(Texture::Kind::Checker, dvec3(0.8), dvec3(0.1, 0.1, 0.3), 0.25)));
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * kPi * k / 8 + 0.3, r = rng.uniform(1.8, 3.0);
    // The brick's colour is drawn before the box's turn: the order gcc gave the two arguments of one call, which
    // clang reversed (SceneDeterminism).
    const int bricks = s.addMaterial(lambert(Texture::Kind::Bricks, rng.color(0.3, 0.8), dvec3(0.85), 0.06));
    const glm::dquat turn = rng.rotation();
    s.add(Box{dvec3(r * std::sin(a), -0.9 + 0.3, -r * std::cos(a)), dvec3(0.25, 0.3, 0.25), turn}, bricks);
    moves(s, groups, s.objects.size() - 1, kGrounded);
  }
  return s;
}

// An indoor room, walls 1.5–3 m away, furniture-like boxes.
Scene room(std::uint64_t seed, MotionGroups& groups) {
  Scene s;
  s.background = Background::Stars;  // never seen: the room is closed
  s.shadows = false;                 // a closed room would shadow the sun entirely: light it like a lamp-lit room
  s.sunDirection = glm::normalize(dvec3(0.3, 1.0, 0.5));
  s.sunColor = dvec3(0.9);
  s.ambient = dvec3(0.5);
  Rng rng(seed);
  const int wall = s.addMaterial(lambert(Texture::Kind::Bricks, dvec3(0.7, 0.35, 0.25), dvec3(0.8, 0.78, 0.72), 0.07));
  const int floor = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.45, 0.3, 0.15), dvec3(0.25, 0.15, 0.08), 0.15));
  const int ceiling = s.addMaterial(lambert(Texture::Kind::Checker, dvec3(0.9), dvec3(0.75), 0.3));
  const double x0 = -2.2, x1 = 2.6, y0 = -1.3, y1 = 1.5, z0 = -3.0, z1 = 1.8, t = 0.1;
  s.add(slab({x0 - t, y0, z0}, {x0, y1, z1}), wall);
  s.add(slab({x1, y0, z0}, {x1 + t, y1, z1}), wall);
  s.add(slab({x0, y0, z0 - t}, {x1, y1, z0}), wall);
  s.add(slab({x0, y0, z1}, {x1, y1, z1 + t}), wall);
  s.add(slab({x0, y0 - t, z0}, {x1, y0, z1}), floor);
  s.add(slab({x0, y1, z0}, {x1, y1 + t, z1}), ceiling);
  // Table with legs, a cabinet, a sofa, shelves, a lamp.
  const int wood = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.55, 0.35, 0.2), dvec3(0.3, 0.18, 0.1), 0.05));
  const size_t table = s.objects.size();
  s.add(slab({-0.6, -0.55, -1.9}, {0.6, -0.5, -1.2}), wood);
  for (double lx : {-0.55, 0.5})
    for (double lz : {-1.85, -1.3}) s.add(slab({lx, y0, lz}, {lx + 0.05, -0.55, lz + 0.05}), wood);
  moves(s, groups, table, kGrounded);
  const int cabinet = s.addMaterial(lambert(Texture::Kind::Checker, dvec3(0.2, 0.4, 0.5), dvec3(0.1, 0.25, 0.35), 0.1));
  s.add(slab({1.7, y0, -2.9}, {2.55, 0.4, -2.3}), cabinet);
  const int sofa = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.2, 0.5, 0.25), dvec3(0.1, 0.3, 0.12), 0.04));
  const size_t sofaFirst = s.objects.size();
  s.add(slab({-2.1, y0, -0.8}, {-1.3, -0.8, 1.2}), sofa);
  s.add(slab({-2.1, -0.8, -0.8}, {-1.9, -0.2, 1.2}), sofa);
  moves(s, groups, sofaFirst, kGrounded);
  for (int k = 0; k < 4; ++k) s.add(slab({2.2, -0.9 + 0.45 * k, 0.2}, {2.55, -0.87 + 0.45 * k, 1.6}), wood);
  for (int k = 0; k < 10; ++k)  // books on the shelves
    s.add(slab({2.25, -0.87 + 0.45 * (k % 4), 0.25 + 0.12 * k}, {2.5, -0.6 + 0.45 * (k % 4), 0.33 + 0.12 * k}),
          s.addMaterial(lambert(Texture::Kind::Solid, rng.color(), dvec3(0.0), 1.0)));
  s.add(Sphere{dvec3(0.0, 1.1, -0.5), 0.15}, s.addMaterial(lambert(Texture::Kind::Solid, dvec3(1.0, 0.95, 0.8), dvec3(0), 1)));
  moves(s, groups, s.objects.size() - 1, kFloating);  // the lamp
  return s;
}

// A ground plane to the horizon, pillars and trees 2–30 m away, sky at infinity.
Scene outdoor(std::uint64_t seed, MotionGroups& groups) {
  Scene s;
  s.background = Background::Sky;
  Rng rng(seed);
  s.add(Plane{dvec3(0.0, -1.6, 0.0), dvec3(0, 1, 0)},
        s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.2, 0.45, 0.12), dvec3(0.45, 0.38, 0.2), 0.5)));
  const int stone = s.addMaterial(lambert(Texture::Kind::Bricks, dvec3(0.6, 0.58, 0.5), dvec3(0.3), 0.15));
  const int bark = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.3, 0.2, 0.1), dvec3(0.15, 0.1, 0.05), 0.05));
  const int leaves = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.1, 0.35, 0.08), dvec3(0.3, 0.55, 0.1), 0.2));
  for (int k = 0; k < 60; ++k) {
    const double a = rng.uniform(-kPi, kPi), r = 2.0 * std::pow(15.0, rng.uniform(0.0, 1.0));  // 2–30 m, log-spread
    const dvec3 base(r * std::sin(a), -1.6, -r * std::cos(a));
    if (k % 2 == 0) {
      s.add(Cylinder{base, rng.uniform(0.2, 0.4), rng.uniform(2.5, 6.0)}, stone);
    } else {
      const double h = rng.uniform(2.0, 4.0);
      const size_t tree = s.objects.size();
      s.add(Cylinder{base, 0.12, h}, bark);
      s.add(Sphere{base + dvec3(0.0, h + 0.6, 0.0), rng.uniform(0.8, 1.4)}, leaves);
      moves(s, groups, tree, kGrounded);
    }
  }
  return s;
}

// A long corridor receding along −z, pillars along the walls, open to the stars at the far end.
Scene corridor(std::uint64_t, MotionGroups& groups) {
  Scene s;
  s.background = Background::Stars;
  s.shadows = false;  // roofed: light it as a lit hallway, not by the sun
  s.sunDirection = glm::normalize(dvec3(0.2, 1.0, 0.3));
  s.sunColor = dvec3(0.8);
  s.ambient = dvec3(0.5);
  const int wall = s.addMaterial(lambert(Texture::Kind::Bricks, dvec3(0.65, 0.55, 0.4), dvec3(0.85), 0.08));
  const int floor = s.addMaterial(lambert(Texture::Kind::Checker, dvec3(0.85), dvec3(0.2), 0.5));
  const int ceiling = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.8), dvec3(0.6), 0.3));
  const int pillar = s.addMaterial(lambert(Texture::Kind::Noise, dvec3(0.5, 0.5, 0.6), dvec3(0.3, 0.3, 0.4), 0.05));
  const double w = 1.1, y0 = -1.5, y1 = 1.2, zNear = 2.0, zFar = -60.0;
  s.add(slab({-w - 0.1, y0, zFar}, {-w, y1, zNear}), wall);
  s.add(slab({w, y0, zFar}, {w + 0.1, y1, zNear}), wall);
  s.add(slab({-w, y0 - 0.1, zFar}, {w, y0, zNear}), floor);
  s.add(slab({-w, y1, zFar}, {w, y1 + 0.1, zNear}), ceiling);
  s.add(slab({-w, y0, zNear}, {w, y1, zNear + 0.1}), wall);  // closed behind the viewer
  for (double z = 0.0; z > zFar; z -= 3.0)
    for (double x : {-w + 0.15, w - 0.15}) {
      s.add(Box{dvec3(x, 0.5 * (y0 + y1), z), dvec3(0.15, 0.5 * (y1 - y0), 0.15), glm::dquat(1, 0, 0, 0)}, pillar);
      moves(s, groups, s.objects.size() - 1, kGrounded);
    }
  return s;
}

// Thin poles and fences in front of a textured backdrop: disocclusion stress.
Scene thin(std::uint64_t seed, MotionGroups& groups) {
  Scene s;
  s.background = Background::Stars;
  s.ambient = dvec3(0.45);
  Rng rng(seed);
  const int backdrop = s.addMaterial(lambert(Texture::Kind::Bricks, dvec3(0.7, 0.3, 0.2), dvec3(0.9), 0.1));
  const int ground = s.addMaterial(lambert(Texture::Kind::Checker, dvec3(0.6), dvec3(0.3), 0.3));
  const int metal = s.addMaterial(lambert(Texture::Kind::Solid, dvec3(0.85, 0.85, 0.2), dvec3(0), 1));
  const int rail = s.addMaterial(lambert(Texture::Kind::Solid, dvec3(0.1, 0.6, 0.9), dvec3(0), 1));
  s.add(Plane{dvec3(0.0, -1.5, 0.0), dvec3(0, 1, 0)}, ground);
  for (int k = 0; k < 12; ++k) {  // a ring of backdrop walls 6 m away
    const double a = 2 * kPi * k / 12;
    s.add(Box{dvec3(6.0 * std::sin(a), 0.0, -6.0 * std::cos(a)), dvec3(1.6, 1.5, 0.1), glm::angleAxis(-a, dvec3(0, 1, 0))}, backdrop);
  }
  for (int k = 0; k < 40; ++k) {  // poles 1–3 m away, 1–2 cm radius
    const double a = rng.uniform(-kPi, kPi), r = rng.uniform(1.0, 3.0);
    s.add(Cylinder{dvec3(r * std::sin(a), -1.5, -r * std::cos(a)), rng.uniform(0.01, 0.02), rng.uniform(1.8, 3.0)}, metal);
    moves(s, groups, s.objects.size() - 1, kGrounded);
  }
  const size_t fence = s.objects.size();
  for (int k = 0; k < 16; ++k) {  // a fence of thin rails and pickets at 1.5 m, in front
    const double a = -kPi / 3 + k * (2 * kPi / 3) / 15;
    s.add(Box{dvec3(1.5 * std::sin(a), -0.9, -1.5 * std::cos(a)), dvec3(0.015, 0.6, 0.015), glm::angleAxis(-a, dvec3(0, 1, 0))}, rail);
  }
  for (double y : {-0.6, -1.1})
    for (int k = 0; k < 15; ++k) {
      const double a0 = -kPi / 3 + k * (2 * kPi / 3) / 15, a1 = a0 + (2 * kPi / 3) / 15;
      const dvec3 p0(1.5 * std::sin(a0), y, -1.5 * std::cos(a0)), p1(1.5 * std::sin(a1), y, -1.5 * std::cos(a1));
      const double am = 0.5 * (a0 + a1);
      s.add(Box{0.5 * (p0 + p1), dvec3(0.5 * glm::length(p1 - p0), 0.012, 0.012), glm::angleAxis(-am, dvec3(0, 1, 0))}, rail);
    }
  moves(s, groups, fence, kGrounded);  // the fence moves as one
  return s;
}

struct Entry {
  BuiltinSceneInfo info;
  Scene (*make)(std::uint64_t, MotionGroups&);
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> list = {
      {{"study", "the paper's test scene: 150 equal cubes floating 1-4 m away, stars at infinity", "every cube drifts and turns"}, &study},
      {{"specular", "a shiny sphere near the viewer (view-dependent highlights), checker floor, sky", "both spheres drift, the brick boxes slide and turn"}, &specular},
      {{"room", "an indoor room with brick walls 1.5-3 m away and furniture-like boxes", "the table and the sofa slide, the lamp drifts"}, &room},
      {{"outdoor", "a ground plane to the horizon, pillars and trees 2-30 m away, sky at infinity", "the trees slide"}, &outdoor},
      {{"corridor", "a long corridor receding 60 m, pillars along the walls, stars at the far end", "the pillars slide and turn"}, &corridor},
      {{"thin", "thin poles and fences 1-3 m away in front of brick walls: disocclusion stress", "the poles slide, the fence slides as one"}, &thin},
  };
  return list;
}

}  // namespace

const std::vector<BuiltinSceneInfo>& builtinScenes() {
  static const std::vector<BuiltinSceneInfo> infos = [] {
    std::vector<BuiltinSceneInfo> v;
    for (const auto& e : entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

Scene makeBuiltinScene(std::string_view name, std::uint64_t seed, double seconds) {
  if (!std::isfinite(seconds)) throw Error("scene time " + std::to_string(seconds) + " s is not finite");
  for (const auto& e : entries()) {
    if (e.info.name != name) continue;
    MotionGroups groups;
    Scene scene = e.make(seed, groups);
    applyMotion(scene, groups, seed, seconds);
    scene.name = std::string(name);
    scene.build();
    return scene;
  }
  std::string known;
  for (const auto& e : entries()) known += (known.empty() ? "" : ", ") + std::string(e.info.name);
  throw Error("unknown scene '" + std::string(name) + "' (built-in scenes: " + known + ")");
}

}  // namespace sosvr
