#include "sosvr/core/data/sos_texels.hpp"

#include "sosvr/core/render/parallel_rows.hpp"

namespace sosvr {

SosTexels toSosTexels(const SosDataset& dataset) {
  SosTexels out;
  out.manifest = dataset.manifest;
  out.frame = dataset.frame;
  parallelRows(4, 0, [&](int k) {
    const PanoramaImages& p = dataset.panoramas[static_cast<size_t>(k)];
    out.panoramas[static_cast<size_t>(k)] = {encodeSrgb8(p.color), p.depth};
  });
  return out;
}

}  // namespace sosvr
