#include "cli_values.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "sosvr/core/data/file_io.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr::app {

namespace {

bool parseInt(const std::string& text, long& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size();
}

}  // namespace

std::pair<int, int> parseSize(const std::string& text) {
  const size_t x = text.find('x');
  long w = 0, h = 0;
  if (x == std::string::npos || !parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h))
    throw Error("size '" + text + "' is not WxH");
  if (w < 1 || h < 1 || w > 65536 || h > 65536) throw Error("size '" + text + "' must be between 1x1 and 65536x65536");
  return {static_cast<int>(w), static_cast<int>(h)};
}

Fov parseFovDegrees(const std::string& text) {
  double v[4];
  const char* p = text.c_str();
  for (int i = 0; i < 4; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(p, &end);
    if (end == p || (i < 3 && *end != ',') || (i == 3 && *end != '\0'))
      throw Error("field of view '" + text + "' is not L,R,U,D in degrees");
    p = end + 1;
  }
  const double k = std::numbers::pi / 180.0;
  Fov fov{v[0] * k, v[1] * k, v[2] * k, v[3] * k};
  try {
    fov.validate();
  } catch (const Error& e) {
    throw Error("field of view '" + text + "': " + e.what());
  }
  return fov;
}

std::vector<int> eyesNamed(const std::string& eye) {
  std::vector<int> eyes;
  if (eye == "left" || eye == "both") eyes.push_back(0);
  if (eye == "right" || eye == "both") eyes.push_back(1);
  if (eyes.empty()) throw Error("--eye " + eye + ": left, right or both");
  return eyes;
}

double parseDistanceOrInf(const std::string& text) {
  if (text == "inf") return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0.0))
    throw Error("distance '" + text + "' must be a positive number of meters or inf");
  return v;
}

void writeTextFile(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](const std::filesystem::path& p) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw Error(path + ": write failed");
  });
}

void requireWritableOutput(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw Error(path + ": is a folder, not a file to write");
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder, ec)) throw Error(path + ": cannot be written: folder " + folder.string() + " does not exist");
  const fs::path probe = folder / ("." + target.filename().string() + ".sosvr-probe");
  std::ofstream test(probe);
  if (!test) throw Error(path + ": cannot be written: folder " + folder.string() + " is not writable");
  test.close();
  fs::remove(probe, ec);
}

void writeJsonFile(const std::string& path, const nlohmann::json& doc) { writeTextFile(path, doc.dump(2) + "\n"); }

}  // namespace sosvr::app
