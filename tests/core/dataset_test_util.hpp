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

/// `count` synthetic datasets (w×h, seeds seed, seed + 1, …; inverse_u16 depth from 0.5 m to infinity) written into
/// `folder` (created) as an image sequence at `rate`; returns them as generated.
inline std::vector<SosDataset> writeSyntheticSequence(const std::filesystem::path& folder, int count, int w, int h, unsigned seed,
                                                      FrameRate rate = FrameRate{30, 1}) {
  std::filesystem::create_directories(folder);
  std::vector<SosDataset> frames;
  for (int k = 0; k < count; ++k) {
    frames.push_back(syntheticDataset(w, h, 1, seed + static_cast<unsigned>(k)));
    frames.back().manifest.depthEncoding = DepthEncoding::inverseU16(0.5, INFINITY);
    writeSosSequenceFrame(folder, frames.back(), k);
  }
  writeSosSequenceManifest(folder, frames[0].manifest, SequenceInfo{rate, count, 0});
  return frames;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace sosvr::test
