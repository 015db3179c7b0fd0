#pragma once
// Small synthetic datasets and scratch folders for the dataset tests.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <algorithm>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sosvr/core/sos_dataset.hpp"

namespace sosvr::test {

/// A fresh empty folder under the system temp dir, removed at the end of the test.
class ScratchFolder {
 public:
  ScratchFolder() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("sosvr_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  /// Entries of the folder (names), to prove nothing was left behind.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

/// A dataset of noise colour and varied depths (including +∞), colour w×h and depth (w/f)×(h/f).
inline SosDataset syntheticDataset(int w, int h, int depthFactor = 1, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  SosDataset d;
  for (auto& p : d.panoramas) {
    p.color = ColorImage(w, h);
    for (auto& v : p.color.rgb) v = unit(rng);
    p.depth = DepthImage(w / depthFactor, h / depthFactor);
    for (size_t i = 0; i < p.depth.values.size(); ++i)
      p.depth.values[i] = i % 7 == 0 ? INFINITY : 0.3f + 50.0f * unit(rng) * unit(rng);
  }
  return d;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace sosvr::test
