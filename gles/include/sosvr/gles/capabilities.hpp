#pragma once
// What the current GL context offers, and whether it meets what the renderer needs. Used by `sosvr probe` and by the
// headless conformance test, so both judge a driver the same way.
#include <string>
#include <vector>

namespace sosvr::gles {

/// One checked capability: its value as text, whether the renderer requires it, and whether it is met.
struct CapabilityCheck {
  std::string name;
  std::string value;
  bool required = true;
  bool ok = false;
};

/// The identity of the driver plus every check, required ones first.
struct CapabilityReport {
  std::string vendor;
  std::string renderer;
  std::string version;
  std::string glslVersion;
  std::vector<std::string> extensions;
  std::vector<CapabilityCheck> checks;

  /// True when every required check is ok.
  bool meetsRequirements() const;
};

/// Renderer minimums (also stated in README's deployment section).
inline constexpr int kRequiredMaxTextureSize = 4096;      // a 4096×2048 panorama in one texture
inline constexpr int kRequiredMaxViewport = 3200;         // half-pixel binning of a 1344×1600 eye: 2688×3200
inline constexpr float kRequiredMaxPointSize = 16.0f;     // splat size at the largest magnification we allow
inline constexpr int kRequiredHighpFloatPrecision = 23;   // mantissa bits: IEEE float32 in fragment shaders

/// Queries the current context. Attachment formats are checked by creating a framebuffer, not by extension names.
CapabilityReport probeCapabilities();

/// probeCapabilities, throwing GlError("this GL driver cannot run the renderer: <check> is missing (<value>)") for the
/// first required capability that is not met. The gate every renderer-using command passes.
CapabilityReport requireRendererCapabilities();

}  // namespace sosvr::gles
