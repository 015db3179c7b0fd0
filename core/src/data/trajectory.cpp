#include "sosvr/core/data/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "sosvr/core/data/csv.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

constexpr std::array<std::string_view, 8> kColumns = {"t", "px", "py", "pz", "qx", "qy", "qz", "qw"};
// Optional, all or none: the eye camera of the row.
constexpr std::array<std::string_view, 6> kCameraColumns = {"fov_left", "fov_right", "fov_up", "fov_down", "width", "height"};
constexpr int kLargestImage = 16384;

double parseNumber(std::string_view field, const std::string& where, std::string_view column) {
  const std::string text(field);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    throw Error(where + ": column " + std::string(column) + ": '" + text + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<TrajectorySample> parseTrajectoryCsv(std::span<const std::byte> bytes, const std::string& source) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::vector<TrajectorySample> samples;
  std::array<int, 8> index{};
  std::array<int, 6> cameraIndex{};
  cameraIndex.fill(-1);
  int nameIndex = -1;
  size_t fieldCount = 0;
  bool haveHeader = false;
  forEachCsvRow(text, [&](int lineNumber, const std::vector<std::string_view>& fields) {
    const std::string where = source + ":" + std::to_string(lineNumber);
    if (!haveHeader) {
      index.fill(-1);
      for (size_t i = 0; i < fields.size(); ++i) {
        bool known = false;
        for (size_t c = 0; c < kColumns.size(); ++c) {
          if (fields[i] == kColumns[c]) {
            if (index[c] >= 0) throw Error(where + ": column " + std::string(kColumns[c]) + " appears twice");
            index[c] = static_cast<int>(i);
            known = true;
          }
        }
        for (size_t c = 0; c < kCameraColumns.size(); ++c) {
          if (fields[i] == kCameraColumns[c]) {
            if (cameraIndex[c] >= 0) throw Error(where + ": column " + std::string(kCameraColumns[c]) + " appears twice");
            cameraIndex[c] = static_cast<int>(i);
            known = true;
          }
        }
        if (fields[i] == "name") {
          nameIndex = static_cast<int>(i);
          known = true;
        }
        if (!known)
          throw Error(where + ": unknown column '" + std::string(fields[i]) +
                      "' (expected t,px,py,pz,qx,qy,qz,qw, optionally name and fov_left,fov_right,fov_up,fov_down,width,height)");
      }
      for (size_t c = 0; c < kColumns.size(); ++c)
        if (index[c] < 0) throw Error(where + ": header lacks column " + std::string(kColumns[c]));
      const auto cameraColumns = std::count_if(cameraIndex.begin(), cameraIndex.end(), [](int i) { return i >= 0; });
      if (cameraColumns != 0 && cameraColumns != static_cast<long>(kCameraColumns.size()))
        throw Error(where + ": camera columns come together: fov_left,fov_right,fov_up,fov_down,width,height");
      fieldCount = fields.size();
      haveHeader = true;
      return;
    }
    if (fields.size() != fieldCount)
      throw Error(where + ": " + std::to_string(fields.size()) + " fields, the header has " + std::to_string(fieldCount));
    double v[8];
    for (size_t c = 0; c < kColumns.size(); ++c) v[c] = parseNumber(fields[static_cast<size_t>(index[c])], where, kColumns[c]);
    TrajectorySample s;
    if (nameIndex >= 0) s.name = std::string(fields[static_cast<size_t>(nameIndex)]);
    s.t = v[0];
    try {
      s.pose = makePose({v[1], v[2], v[3]}, quatFromXyzw(v[4], v[5], v[6], v[7]));
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    if (cameraIndex[0] >= 0) {
      double cam[6];
      for (size_t c = 0; c < kCameraColumns.size(); ++c)
        cam[c] = parseNumber(fields[static_cast<size_t>(cameraIndex[c])], where, kCameraColumns[c]);
      TrajectoryCamera camera;
      const double toRadians = 3.14159265358979323846 / 180.0;
      camera.fov = Fov{cam[0] * toRadians, cam[1] * toRadians, cam[2] * toRadians, cam[3] * toRadians};
      try {
        camera.fov.validate();
      } catch (const Error& e) {
        throw Error(where + ": " + e.what());
      }
      for (int k : {4, 5})
        if (cam[k] != std::floor(cam[k]) || cam[k] < 1 || cam[k] > kLargestImage)
          throw Error(where + ": column " + std::string(kCameraColumns[static_cast<size_t>(k)]) + ": " + std::to_string(cam[k]) +
                      " is not a whole number of pixels in 1.." + std::to_string(kLargestImage));
      camera.width = static_cast<int>(cam[4]);
      camera.height = static_cast<int>(cam[5]);
      s.camera = camera;
    }
    if (!samples.empty() && s.t < samples.back().t) throw Error(where + ": time goes backwards");
    samples.push_back(std::move(s));
  });
  if (!haveHeader) throw Error(source + ": empty trajectory (no header line)");
  return samples;
}

std::vector<TrajectorySample> syntheticTrajectory(int frames, double radius, double halfHeight, double rateHz) {
  std::vector<TrajectorySample> out;
  for (int k = 0; k < frames; ++k) {
    const double t = k / rateHz, w = 2.0 * 3.14159265358979323846 / 4.0;  // a 4 s cycle
    TrajectorySample s;
    s.t = t;
    s.pose.position = {0.8 * radius * std::sin(w * t), 0.8 * halfHeight * std::sin(2.0 * w * t), -0.4 * radius * std::sin(2.0 * w * t)};
    s.pose.orientation = glm::angleAxis(0.6 * std::sin(0.5 * w * t), glm::dvec3(0, 1, 0)) *
                         glm::angleAxis(0.15 * std::sin(w * t), glm::dvec3(1, 0, 0));
    out.push_back(s);
  }
  return out;
}

std::string formatTrajectoryCsv(const std::vector<TrajectorySample>& samples, bool withNames) {
  // The camera columns where every row has a camera (a row without one could not say so).
  const bool cameras = !samples.empty() && std::all_of(samples.begin(), samples.end(), [](const auto& s) { return s.camera.has_value(); });
  std::string out = withNames ? "name,t,px,py,pz,qx,qy,qz,qw" : "t,px,py,pz,qx,qy,qz,qw";
  out += cameras ? ",fov_left,fov_right,fov_up,fov_down,width,height\n" : "\n";
  char line[512];
  const double toDegrees = 180.0 / 3.14159265358979323846;
  for (const auto& s : samples) {
    if (withNames) out += s.name + ",";
    const auto& p = s.pose.position;
    const auto& q = s.pose.orientation;
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", s.t, p.x, p.y, p.z, q.x, q.y, q.z, q.w);
    out += line;
    if (cameras) {
      const Fov& f = s.camera->fov;
      std::snprintf(line, sizeof line, ",%.17g,%.17g,%.17g,%.17g,%d,%d", f.angleLeft * toDegrees, f.angleRight * toDegrees,
                    f.angleUp * toDegrees, f.angleDown * toDegrees, s.camera->width, s.camera->height);
      out += line;
    }
    out += '\n';
  }
  return out;
}

}  // namespace sosvr
