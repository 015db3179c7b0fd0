#pragma once
// Small synthetic datasets for the dataset tests (and, through scratch_folder.hpp, their folders).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_folder.hpp"
#include "sosvr/core/data/sos_dataset.hpp"

namespace sosvr::test {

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
