#pragma once
// The renderer's knobs (DESIGN.md "The rendering pipeline"). Every one that trades speed for accuracy is here, shared
// by the GLES renderer and the CPU reference so that both run the same algorithm.
#include <string_view>

namespace sosvr {

/// Half-pixel binning splats into a 2× target per axis (the paper's); integer binning into a 1× target.
enum class Binning { Half, Integer };
/// Where the splat keeps its distances. Packed (the default): one RGBA32F binned target, a hypothesis per channel,
/// closed all at once; sequential: the binned depth buffer alone, one hypothesis at a time (121 MB of render targets
/// at 1344×1600 instead of 258 MB, four closing passes instead of one: 0–40% slower on llvmpipe). Both compute the
/// same distances.
enum class SplatTargets { Packed, Sequential };
/// What the distance targets hold. Float (the default): 32-bit distances and depth. Half: 16-bit float splat and
/// hypothesis targets and a 16-bit depth buffer, about 4e-4 of the distance (a memory and bandwidth knob for tiled
/// mobile GPUs: render targets 151 MB at 1344×1600 instead of 258 MB; the same speed on llvmpipe).
enum class TargetPrecision { Float, Half };
/// How densely depth edges are splatted when depthDownsample > 1. Downsampled (the default): like every other tile.
/// Full: the tiles that hold a depth edge (depth_edges.hpp) are splatted at every sample, so silhouettes stay where
/// the full splat puts them, and only smooth surfaces take the fewer, larger points.
enum class EdgeDensity { Downsampled, Full };
/// How colour is read from a panorama in the lookup pass.
enum class LookupFilter { Nearest, Bilinear, Bicubic };
/// Which resolution of a panorama the lookup reads. Off (the paper's): the panorama itself, whatever an eye pixel
/// covers of it. Trilinear: where an eye pixel covers more than two texels (from the lookup's screen-space
/// derivatives, in angle: the seam unwrapped, x texels shrunk by cos(elevation)), the hardware's trilinear filter of
/// the colour mip chain at that footprint, blended in from level 0's filtered read; elsewhere level 0 alone, exactly
/// as off. (A single rounded level read with the filter's taps measured 1.3 dB below off: it steps.)
enum class Footprint { Off, Trilinear };
/// Where push-pull hole filling takes a hole's colour from. All (the default): every covered pixel around it,
/// weighted by 1 + min(distance, 100 m). Background: at each level of the pyramid only the farthest surface there
/// (within kHoleFillLayerTolerance), so a disocclusion takes the colour of what it uncovers, not of the occluder in
/// front of it, at any depth ratio (the weights lean on the background only where it is many times farther).
enum class HoleFillFrom { All, Background };

struct RenderSettings {
  int depthDownsample = 1;       ///< 1, 2, 4 or 8: splat every n-th depth sample per axis (fewer, larger points)
  EdgeDensity edgeDensity = EdgeDensity::Downsampled;
  Binning binning = Binning::Half;
  int closingRadius = 2;         ///< morphological closing radius in binned pixels (0: none)
  LookupFilter filter = LookupFilter::Bicubic;
  Footprint footprint = Footprint::Off;
  int hypotheses = 4;            ///< 4, or the 2 or 1 panoramas whose vantage is nearest the eye
  double eyeScale = 1.0;         ///< internal resolution relative to the output, (0, 2] (above 1: supersampled)
  double beta = 25.0;            ///< softmax sharpness (1/m) of the view-dependent blend
  double depthTolerance = 0.05;  ///< relative: hypotheses nearer than (1 + tol)·nearest blend, farther ones lose
  int refineIterations = 0;      ///< fixed-point steps moving each hypothesis's distance onto its panorama's depth surface
  bool holeFill = true;          ///< push-pull inpainting of pixels no hypothesis covers
  HoleFillFrom holeFillFrom = HoleFillFrom::All;
  bool cullTiles = true;         ///< skip panorama tiles outside the eye's frustum (exact: no pixel changes)
  bool listFiniteSamples = true; ///< splat only the finite samples of tiles that also hold infinite ones, listed (exact)
  bool skipFarField = true;      ///< resolve tiles whose parallax is below half an eye pixel by direction alone
  int maxPointSize = 16;         ///< largest splat, in binned pixels
  SplatTargets splatTargets = SplatTargets::Sequential;  ///< one hypothesis at a time through the depth buffer (exact to 1e-5)
  TargetPrecision targetPrecision = TargetPrecision::Float;
  bool classifyPixels = true;    ///< merge each class of eye pixels (far field, the rest) with its own program (exact)
  bool maskClosing = true;       ///< close only the eye pixels whose window can hold a distance, by stencil (exact)

  int binFactor() const { return binning == Binning::Half ? 2 : 1; }
  /// Throws sosvr::Error naming the knob when a value is out of its range in the knob table (knob_table.hpp).
  void validate() const;
};

std::string_view binningName(Binning binning);
Binning parseBinning(std::string_view name);             ///< "half" or "integer"
std::string_view splatTargetsName(SplatTargets targets);
SplatTargets parseSplatTargets(std::string_view name);  ///< "packed" or "sequential"
std::string_view targetPrecisionName(TargetPrecision precision);
TargetPrecision parseTargetPrecision(std::string_view name);  ///< "float" or "half"
std::string_view edgeDensityName(EdgeDensity density);
EdgeDensity parseEdgeDensity(std::string_view name);  ///< "downsampled" or "full"
std::string_view lookupFilterName(LookupFilter filter);
LookupFilter parseLookupFilter(std::string_view name);   ///< "nearest", "bilinear" or "bicubic"
std::string_view footprintName(Footprint footprint);
Footprint parseFootprint(std::string_view name);         ///< "off" or "trilinear"
std::string_view holeFillFromName(HoleFillFrom from);
HoleFillFrom parseHoleFillFrom(std::string_view name);   ///< "all" or "background"

}  // namespace sosvr
