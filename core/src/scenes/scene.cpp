// Ray-shape intersection and the bounding volume hierarchy of Scene.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "sosvr/core/scenes/scene.hpp"

namespace sosvr {

namespace {

using glm::dvec3;

struct Aabb {
  dvec3 lo{std::numeric_limits<double>::infinity()};
  dvec3 hi{-std::numeric_limits<double>::infinity()};
  void grow(const Aabb& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  dvec3 centre() const { return 0.5 * (lo + hi); }
};

Aabb bounds(const Shape& shape) {
  if (const auto* s = std::get_if<Sphere>(&shape)) return {s->centre - dvec3(s->radius), s->centre + dvec3(s->radius)};
  if (const auto* b = std::get_if<Box>(&shape)) {
    const glm::dmat3 r = glm::mat3_cast(b->orientation);
    const dvec3 extent = glm::abs(r[0]) * b->halfSize.x + glm::abs(r[1]) * b->halfSize.y + glm::abs(r[2]) * b->halfSize.z;
    return {b->centre - extent, b->centre + extent};
  }
  const auto& c = std::get<Cylinder>(shape);
  return {c.base - dvec3(c.radius, 0.0, c.radius), c.base + dvec3(c.radius, c.height, c.radius)};
}

// Faces the normal against the incoming ray, so shading and shadow offsets work from inside too.
dvec3 facing(const dvec3& n, const dvec3& d) { return glm::dot(n, d) > 0.0 ? -n : n; }

bool hitSphere(const Sphere& s, const dvec3& o, const dvec3& d, double tMin, double tMax, Hit& hit) {
  const dvec3 oc = o - s.centre;
  const double b = glm::dot(oc, d);
  const double c = glm::dot(oc, oc) - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  // The far root without cancellation, then the near one from the product of roots (c = t0·t1).
  const double q = b > 0.0 ? -b - root : -b + root;
  double t0 = q, t1 = q != 0.0 ? c / q : q;
  if (t0 > t1) std::swap(t0, t1);
  const double t = t0 > tMin ? t0 : t1;
  if (!(t > tMin && t < tMax)) return false;
  hit.t = t;
  hit.local = oc + t * d;
  hit.normal = facing(hit.local / s.radius, d);
  return true;
}

bool hitBox(const Box& b, const dvec3& o, const dvec3& d, double tMin, double tMax, Hit& hit) {
  const glm::dquat inv = glm::conjugate(b.orientation);
  const dvec3 lo = inv * (o - b.centre), ld = inv * d;
  double tNear = -std::numeric_limits<double>::infinity(), tFar = std::numeric_limits<double>::infinity();
  int nearAxis = 0, farAxis = 0;
  for (int a = 0; a < 3; ++a) {
    if (ld[a] == 0.0) {
      if (std::abs(lo[a]) > b.halfSize[a]) return false;
      continue;
    }
    double t0 = (-b.halfSize[a] - lo[a]) / ld[a], t1 = (b.halfSize[a] - lo[a]) / ld[a];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tNear) { tNear = t0; nearAxis = a; }
    if (t1 < tFar) { tFar = t1; farAxis = a; }
    if (tNear > tFar) return false;
  }
  const bool useNear = tNear > tMin;
  const double t = useNear ? tNear : tFar;
  if (!(t > tMin && t < tMax)) return false;
  const int axis = useNear ? nearAxis : farAxis;
  const dvec3 p = lo + t * ld;
  dvec3 n(0.0);
  n[axis] = p[axis] > 0.0 ? 1.0 : -1.0;
  hit.t = t;
  hit.local = p;
  hit.normal = facing(b.orientation * n, d);
  return true;
}

bool hitCylinder(const Cylinder& c, const dvec3& o, const dvec3& d, double tMin, double tMax, Hit& hit) {
  const dvec3 oc = o - c.base;
  bool found = false;
  double best = tMax;
  dvec3 normal(0.0);
  // Side: (ox + t dx)² + (oz + t dz)² = r².
  const double a = d.x * d.x + d.z * d.z;
  if (a > 0.0) {
    const double b = oc.x * d.x + oc.z * d.z;
    const double cc = oc.x * oc.x + oc.z * oc.z - c.radius * c.radius;
    const double disc = b * b - a * cc;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      for (double t : {(-b - root) / a, (-b + root) / a}) {
        const double y = oc.y + t * d.y;
        if (t > tMin && t < best && y >= 0.0 && y <= c.height) {
          best = t;
          normal = glm::normalize(dvec3(oc.x + t * d.x, 0.0, oc.z + t * d.z));
          found = true;
        }
      }
    }
  }
  // Caps.
  if (d.y != 0.0) {
    for (double y : {0.0, c.height}) {
      const double t = (y - oc.y) / d.y;
      const double x = oc.x + t * d.x, z = oc.z + t * d.z;
      if (t > tMin && t < best && x * x + z * z <= c.radius * c.radius) {
        best = t;
        normal = dvec3(0.0, y == 0.0 ? -1.0 : 1.0, 0.0);
        found = true;
      }
    }
  }
  if (!found) return false;
  hit.t = best;
  hit.local = oc + best * d;
  hit.normal = facing(normal, d);
  return true;
}

bool hitPlane(const Plane& p, const dvec3& o, const dvec3& d, double tMin, double tMax, Hit& hit) {
  const double denom = glm::dot(p.normal, d);
  if (denom == 0.0) return false;
  const double t = glm::dot(p.point - o, p.normal) / denom;
  if (!(t > tMin && t < tMax)) return false;
  hit.t = t;
  hit.local = o + t * d - p.point;
  hit.normal = facing(p.normal, d);
  return true;
}

bool hitShape(const Shape& shape, const dvec3& o, const dvec3& d, double tMin, double tMax, Hit& hit) {
  return std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Sphere>) return hitSphere(s, o, d, tMin, tMax, hit);
        else if constexpr (std::is_same_v<T, Box>) return hitBox(s, o, d, tMin, tMax, hit);
        else if constexpr (std::is_same_v<T, Cylinder>) return hitCylinder(s, o, d, tMin, tMax, hit);
        else return hitPlane(s, o, d, tMin, tMax, hit);
      },
      shape);
}

bool hitAabb(const dvec3& lo, const dvec3& hi, const dvec3& o, const dvec3& invD, double tMin, double tMax) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (lo[a] - o[a]) * invD[a], t1 = (hi[a] - o[a]) * invD[a];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tMin) tMin = t0;
    if (t1 < tMax) tMax = t1;
    if (!(tMin <= tMax)) return false;  // NaN (ray in a slab face) counts as a miss only if truly outside
  }
  return true;
}

}  // namespace

int Scene::addMaterial(const Material& material) {
  materials.push_back(material);
  return static_cast<int>(materials.size()) - 1;
}

void Scene::add(const Shape& shape, int material) { objects.push_back({shape, material}); }

void Scene::build() {
  nodes_.clear();
  leafObjects_.clear();
  unbounded_.clear();
  std::vector<int> items;
  for (int i = 0; i < static_cast<int>(objects.size()); ++i)
    (std::holds_alternative<Plane>(objects[static_cast<size_t>(i)].shape) ? unbounded_ : items).push_back(i);
  if (!items.empty()) buildNode(items, 0, static_cast<int>(items.size()));
}

int Scene::buildNode(std::vector<int>& items, int begin, int end) {
  Aabb box, centres;
  for (int i = begin; i < end; ++i) {
    const Aabb b = bounds(objects[static_cast<size_t>(items[static_cast<size_t>(i)])].shape);
    box.grow(b);
    centres.grow({b.centre(), b.centre()});
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({box.lo, box.hi});
  if (end - begin <= 4) {
    nodes_[static_cast<size_t>(index)].first = static_cast<int>(leafObjects_.size());
    nodes_[static_cast<size_t>(index)].count = end - begin;
    for (int i = begin; i < end; ++i) leafObjects_.push_back(items[static_cast<size_t>(i)]);
    return index;
  }
  const dvec3 extent = centres.hi - centres.lo;
  const int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
  const int mid = (begin + end) / 2;
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end, [&](int a, int b) {
    return bounds(objects[static_cast<size_t>(a)].shape).centre()[axis] <
           bounds(objects[static_cast<size_t>(b)].shape).centre()[axis];
  });
  const int left = buildNode(items, begin, mid);
  const int right = buildNode(items, mid, end);
  nodes_[static_cast<size_t>(index)].left = left;
  nodes_[static_cast<size_t>(index)].right = right;
  return index;
}

// Walks the hierarchy for hits in (tMin, tMax): the nearest into `best`, or with `anyHit` (best null) returns at the
// first, which a shadow ray needs and which spares it the rest of the walk.
bool Scene::walk(const dvec3& o, const dvec3& d, double tMin, double tMax, Hit* best) const {
  Hit candidate;
  bool found = false;
  const auto take = [&](const SceneObject& object) {
    found = true;
    if (!best) return;
    *best = candidate;
    best->material = object.material;
    tMax = candidate.t;
  };
  for (int i : unbounded_) {
    const SceneObject& object = objects[static_cast<size_t>(i)];
    if (hitShape(object.shape, o, d, tMin, tMax, candidate)) {
      take(object);
      if (!best) return true;
    }
  }
  if (nodes_.empty()) return found;
  const dvec3 invD = 1.0 / d;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<size_t>(stack[--top])];
    if (!hitAabb(node.lo, node.hi, o, invD, tMin, tMax)) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const SceneObject& object = objects[static_cast<size_t>(leafObjects_[static_cast<size_t>(k)])];
        if (hitShape(object.shape, o, d, tMin, tMax, candidate)) {
          take(object);
          if (!best) return true;
        }
      }
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return found;
}

std::optional<Hit> Scene::intersect(const dvec3& o, const dvec3& d, double tMin, double tMax) const {
  Hit best;
  if (!walk(o, d, tMin, tMax, &best)) return std::nullopt;
  return best;
}

bool Scene::occluded(const dvec3& o, const dvec3& d, double tMin, double tMax) const { return walk(o, d, tMin, tMax, nullptr); }

}  // namespace sosvr
