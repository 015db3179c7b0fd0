#include "sosvr/core/render/render_settings.hpp"

#include <cmath>
#include <string>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/knob_table.hpp"

namespace sosvr {

void RenderSettings::validate() const { validateKnobs(*this); }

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

std::string_view targetPrecisionName(TargetPrecision p) { return p == TargetPrecision::Float ? "float" : "half"; }

TargetPrecision parseTargetPrecision(std::string_view name) {
  if (name == "float") return TargetPrecision::Float;
  if (name == "half") return TargetPrecision::Half;
  throw Error("unknown target precision '" + std::string(name) + "' (expected float or half)");
}

std::string_view edgeDensityName(EdgeDensity d) { return d == EdgeDensity::Downsampled ? "downsampled" : "full"; }

EdgeDensity parseEdgeDensity(std::string_view name) {
  if (name == "downsampled") return EdgeDensity::Downsampled;
  if (name == "full") return EdgeDensity::Full;
  throw Error("unknown edge density '" + std::string(name) + "' (expected downsampled or full)");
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

std::string_view footprintName(Footprint f) {
  switch (f) {
    case Footprint::Off: return "off";
    case Footprint::Trilinear: return "trilinear";
  }
  return "off";
}

Footprint parseFootprint(std::string_view name) {
  if (name == "off") return Footprint::Off;
  if (name == "trilinear") return Footprint::Trilinear;
  throw Error("unknown footprint '" + std::string(name) + "' (expected off or trilinear)");
}

std::string_view holeFillFromName(HoleFillFrom from) { return from == HoleFillFrom::All ? "all" : "background"; }

HoleFillFrom parseHoleFillFrom(std::string_view name) {
  if (name == "all") return HoleFillFrom::All;
  if (name == "background") return HoleFillFrom::Background;
  throw Error("unknown hole fill source '" + std::string(name) + "' (expected all or background)");
}

}  // namespace sosvr
