#include "sosvr/core/render_settings.hpp"

#include <cmath>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

void RenderSettings::validate() const {
  if (depthDownsample != 1 && depthDownsample != 2 && depthDownsample != 4)
    throw Error("depth downsampling must be 1, 2 or 4 (got " + std::to_string(depthDownsample) + ")");
  if (closingRadius < 0 || closingRadius > 16) throw Error("closing radius must be 0..16 binned pixels");
  if (hypotheses != 1 && hypotheses != 2 && hypotheses != 4) throw Error("hypotheses must be 4, 2 or 1");
  if (!(eyeScale > 0.0 && eyeScale <= 1.0)) throw Error("eye scale must be in (0, 1]");
  if (!std::isfinite(beta) || beta < 0.0) throw Error("beta must be a finite number >= 0");
  if (!std::isfinite(depthTolerance) || depthTolerance < 0.0) throw Error("depth tolerance must be >= 0");
  if (maxPointSize < 1 || maxPointSize > 64) throw Error("max point size must be 1..64");
  if (refineIterations < 0 || refineIterations > 8) throw Error("refine iterations must be 0..8");
}

std::string_view binningName(Binning b) { return b == Binning::Half ? "half" : "integer"; }

Binning parseBinning(std::string_view name) {
  if (name == "half") return Binning::Half;
  if (name == "integer") return Binning::Integer;
  throw Error("unknown binning '" + std::string(name) + "' (expected half or integer)");
}

std::string_view splatTargetsName(SplatTargets t) { return t == SplatTargets::Packed ? "packed" : "sequential"; }

SplatTargets parseSplatTargets(std::string_view name) {
  if (name == "packed") return SplatTargets::Packed;
  if (name == "sequential") return SplatTargets::Sequential;
  throw Error("unknown splat targets '" + std::string(name) + "' (expected packed or sequential)");
}

std::string_view lookupFilterName(LookupFilter f) {
  switch (f) {
    case LookupFilter::Nearest: return "nearest";
    case LookupFilter::Bilinear: return "bilinear";
    case LookupFilter::Bicubic: return "bicubic";
  }
  return "bicubic";
}

LookupFilter parseLookupFilter(std::string_view name) {
  if (name == "nearest") return LookupFilter::Nearest;
  if (name == "bilinear") return LookupFilter::Bilinear;
  if (name == "bicubic") return LookupFilter::Bicubic;
  throw Error("unknown lookup filter '" + std::string(name) + "' (expected nearest, bilinear or bicubic)");
}

}  // namespace sosvr
