#include "sosvr/hmd/optics/viewer_profile.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr::hmd {

namespace {

using nlohmann::json;

double positive(const json& j, const char* key, const std::string& source) {
  if (!j.contains(key) || !j[key].is_number()) throw Error(source + ": '" + key + "' is missing or not a number");
  const double v = j[key].get<double>();
  if (!(v > 0.0) || !std::isfinite(v)) throw Error(source + ": '" + key + "' must be positive");
  return v;
}

template <size_t N>
std::array<double, N> numbers(const json& j, const char* key, const std::string& source) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != N)
    throw Error(source + ": '" + key + "' must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) {
    if (!j[key][i].is_number()) throw Error(source + ": '" + key + "' must be an array of " + std::to_string(N) + " numbers");
    out[i] = j[key][i].get<double>();
    if (!std::isfinite(out[i])) throw Error(source + ": '" + key + "' holds a non-finite number");
  }
  return out;
}

double screenRadius(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace

glm::dvec2 ViewerProfile::lensCenterM(Eye eye) const {
  const double x = eye == Eye::Left ? viewportWidthM() - lens_separation_m / 2 : lens_separation_m / 2;
  return {x, lens_center_y_m};
}

ViewerProfile parseViewerProfile(std::span<const std::byte> text, const std::string& source) {
  const auto* begin = reinterpret_cast<const char*>(text.data());
  const json j = json::parse(begin, begin + text.size(), nullptr, false);
  if (j.is_discarded()) throw Error(source + ": invalid JSON");
  if (!j.is_object()) throw Error(source + ": a viewer profile is a JSON object");
  ViewerProfile p;
  p.name = "unnamed viewer";
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw Error(source + ": 'name' must be a string");
    p.name = j["name"].get<std::string>();
  }
  const std::string model = j.contains("model") && j["model"].is_string() ? j["model"].get<std::string>() : "";
  if (model == "panotools") {
    p.lens.kind = LensModelKind::Panotools;
    p.lens.panotools = numbers<4>(j, "coefficients", source);
  } else if (model == "cardboard") {
    p.lens.kind = LensModelKind::Cardboard;
    p.lens.cardboard = numbers<2>(j, "coefficients", source);
  } else {
    throw Error(source + ": 'model' must be \"panotools\" or \"cardboard\"");
  }
  if (j.contains("chromatic_aberration")) p.chromatic = numbers<3>(j, "chromatic_aberration", source);
  for (double c : p.chromatic)
    if (!(c > 0.5 && c < 2.0)) throw Error(source + ": 'chromatic_aberration' scales must lie in (0.5, 2)");
  const auto pixels = numbers<2>(j, "screen_size_px", source);
  const auto metres = numbers<2>(j, "screen_size_m", source);
  if (!(pixels[0] >= 2 && pixels[1] >= 1 && pixels[0] <= 16384 && pixels[1] <= 16384) || pixels[0] != std::floor(pixels[0]) ||
      pixels[1] != std::floor(pixels[1]))
    throw Error(source + ": 'screen_size_px' must be two whole numbers in 1 ... 16384");
  if (!(metres[0] > 0.0 && metres[1] > 0.0)) throw Error(source + ": 'screen_size_m' must be positive");
  p.screen_width_px = static_cast<int>(pixels[0]);
  p.screen_height_px = static_cast<int>(pixels[1]);
  p.screen_width_m = metres[0];
  p.screen_height_m = metres[1];
  p.lens_separation_m = positive(j, "lens_separation_m", source);
  p.lens_center_y_m = j.contains("lens_center_y_m") ? positive(j, "lens_center_y_m", source) : p.screen_height_m / 2;
  p.radius_scale_m = positive(j, "radius_scale_m", source);
  p.image_distance_m = positive(j, "image_distance_m", source);
  if (p.lens_separation_m >= p.screen_width_m) throw Error(source + ": 'lens_separation_m' is wider than the screen");
  // The inverse must be unique over every point of the viewport: the farthest corner from the lens bounds r_d.
  const glm::dvec2 c = p.lensCenterM(Eye::Left);
  const double far = std::max({screenRadius(c.x, c.y), screenRadius(p.viewportWidthM() - c.x, c.y),
                               screenRadius(c.x, p.screen_height_m - c.y), screenRadius(p.viewportWidthM() - c.x, p.screen_height_m - c.y)});
  const double maxRd = far / p.radius_scale_m;
  const double maxRu = p.lens.undistortedRadius(maxRd) * 2.0;
  if (!p.lens.monotonicUpTo(p.lens.kind == LensModelKind::Panotools ? maxRd : maxRu))
    throw Error(source + ": the lens polynomial is not monotonic over the screen");
  return p;
}

ViewerProfile readViewerProfile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open viewer profile");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parseViewerProfile(std::as_bytes(std::span(text)), path);
}

glm::dvec2 tangentFromScreen(const ViewerProfile& p, Eye eye, glm::dvec2 ndc, int channel) {
  const glm::dvec2 metres = (ndc + 1.0) * 0.5 * glm::dvec2(p.viewportWidthM(), p.screen_height_m);
  const glm::dvec2 delta = metres - p.lensCenterM(eye);
  const double rd = glm::length(delta) / p.radius_scale_m;
  if (rd == 0.0) return {0.0, 0.0};
  const double ru = p.lens.undistortedRadius(rd) * p.chromatic[static_cast<size_t>(channel)];
  return delta / glm::length(delta) * (ru * p.radius_scale_m / p.image_distance_m);
}

glm::dvec2 screenFromTangent(const ViewerProfile& p, Eye eye, glm::dvec2 tangent, int channel) {
  const double t = glm::length(tangent);
  glm::dvec2 delta(0.0);
  if (t > 0.0) {
    const double ru = t * p.image_distance_m / p.radius_scale_m / p.chromatic[static_cast<size_t>(channel)];
    delta = tangent / t * (p.lens.distortedRadius(ru) * p.radius_scale_m);
  }
  const glm::dvec2 metres = p.lensCenterM(eye) + delta;
  return metres / glm::dvec2(p.viewportWidthM(), p.screen_height_m) * 2.0 - 1.0;
}

Fov eyeFov(const ViewerProfile& p, Eye eye) {
  const glm::dvec2 c = p.lensCenterM(eye);
  const glm::dvec2 cNdc = c / glm::dvec2(p.viewportWidthM(), p.screen_height_m) * 2.0 - 1.0;
  Fov fov;
  fov.angleLeft = std::atan(tangentFromScreen(p, eye, {-1.0, cNdc.y}, 1).x);
  fov.angleRight = std::atan(tangentFromScreen(p, eye, {1.0, cNdc.y}, 1).x);
  fov.angleUp = std::atan(tangentFromScreen(p, eye, {cNdc.x, 1.0}, 1).y);
  fov.angleDown = std::atan(tangentFromScreen(p, eye, {cNdc.x, -1.0}, 1).y);
  return fov;
}

glm::dvec2 eyeUvFromTangent(const Fov& fov, glm::dvec2 t) {
  const double l = std::tan(fov.angleLeft), r = std::tan(fov.angleRight), u = std::tan(fov.angleUp), d = std::tan(fov.angleDown);
  return {(t.x - l) / (r - l), (u - t.y) / (u - d)};
}

glm::dvec2 tangentFromEyeUv(const Fov& fov, glm::dvec2 uv) {
  const double l = std::tan(fov.angleLeft), r = std::tan(fov.angleRight), u = std::tan(fov.angleUp), d = std::tan(fov.angleDown);
  return {l + uv.x * (r - l), u - uv.y * (u - d)};
}

}  // namespace sosvr::hmd
