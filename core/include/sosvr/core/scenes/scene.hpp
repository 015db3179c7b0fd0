#pragma once
// Analytic scenes for ground truth: spheres, oriented boxes, vertical cylinders and infinite planes with procedural
// textures, Lambertian and Phong materials, one sun, and a background at infinity (stars or sky). The ray tracer
// (ray_tracer.hpp) renders SOS panoramas and eye views of them.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sosvr {

/// A procedural texture evaluated at an object-space point, so detail is fixed to the surface.
struct Texture {
  enum class Kind { Solid, Checker, Bricks, Noise };
  Kind kind = Kind::Solid;
  glm::dvec3 colorA{0.5};
  glm::dvec3 colorB{0.5};  ///< second checker colour, mortar for bricks, the other noise extreme
  double scale = 1.0;      ///< checker cell, brick height, noise feature size (meters)
};

/// Diffuse texture plus an optional Phong highlight: `specular` > 0 makes the colour depend on the viewing ray.
struct Material {
  Texture texture;
  glm::dvec3 specular{0.0};
  double shininess = 32.0;
};

struct Sphere {
  glm::dvec3 centre{0.0};
  double radius = 1.0;
};
/// A box of half extents `halfSize` rotated by `orientation` about its centre.
struct Box {
  glm::dvec3 centre{0.0};
  glm::dvec3 halfSize{0.5};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
};
/// A capped cylinder standing on `base`, axis +y.
struct Cylinder {
  glm::dvec3 base{0.0};
  double radius = 0.1;
  double height = 1.0;
};
/// The infinite plane through `point` with unit normal `normal`.
struct Plane {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};
};

using Shape = std::variant<Sphere, Box, Cylinder, Plane>;

struct SceneObject {
  Shape shape;
  int material = 0;
};

/// What lies at infinity: a star field on black (with a faint nebula), or a daylight sky with clouds and the sun's glow.
enum class Background { Stars, Sky };

/// A ray hit: distance along the unit ray, world normal facing the ray, object-space point for texturing.
struct Hit {
  double t = 0.0;
  glm::dvec3 normal{0.0};
  glm::dvec3 local{0.0};
  int material = 0;
};

/// A scene ready to trace: objects, materials, light and background, with a bounding volume hierarchy over the
/// finite objects (build() after the last addition).
class Scene {
 public:
  std::string name;
  std::vector<Material> materials;
  std::vector<SceneObject> objects;
  Background background = Background::Stars;
  glm::dvec3 sunDirection = glm::normalize(glm::dvec3(0.4, 0.8, 0.3));  ///< towards the sun
  glm::dvec3 sunColor{2.2};
  glm::dvec3 ambient{0.35};
  bool shadows = true;

  int addMaterial(const Material& material);
  void add(const Shape& shape, int material);
  /// Builds the hierarchy; call once all objects are added.
  void build();

  /// The nearest hit with t in (tMin, tMax) along origin + t·direction (direction unit length).
  std::optional<Hit> intersect(const glm::dvec3& origin, const glm::dvec3& direction, double tMin = 1e-9,
                               double tMax = 1e300) const;
  /// Whether anything lies along the ray within (tMin, tMax).
  bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tMin, double tMax) const;

  /// Linear radiance seen along a ray from `origin`: the shaded hit, or the background by direction alone.
  /// `distance` receives the hit distance (+∞ for the background).
  glm::dvec3 radiance(const glm::dvec3& origin, const glm::dvec3& direction, double* distance = nullptr) const;
  /// The background's radiance in a direction (depends on nothing else).
  glm::dvec3 backgroundRadiance(const glm::dvec3& direction) const;

 private:
  struct Node {
    glm::dvec3 lo, hi;
    int left = -1, right = -1;  ///< children, or -1 for a leaf
    int first = 0, count = 0;   ///< leaf: range in leafObjects_
  };
  int buildNode(std::vector<int>& items, int begin, int end);
  bool walk(const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax, Hit* best) const;

  std::vector<Node> nodes_;
  std::vector<int> leafObjects_;
  std::vector<int> unbounded_;  ///< planes, tested outside the hierarchy
};

}  // namespace sosvr
