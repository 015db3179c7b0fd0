#include "sosvr/gles/capabilities.hpp"

#include <cstdio>

#include "sosvr/gles/extensions.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/gl.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {

namespace {

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

// Renders into a 4×4 texture of `format`: the only reliable answer to "is this colour-renderable" across drivers.
bool colourAttachmentWorks(GLenum format) {
  Texture2D texture;
  texture.allocate(format, 4, 4);
  Framebuffer fbo;
  fbo.attach(GL_COLOR_ATTACHMENT0, texture);
  const bool complete = fbo.status() == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return complete && takeGlErrors().empty();
}

bool depthAttachmentWorks(GLenum format) {
  Texture2D colour;
  colour.allocate(GL_RGBA8, 4, 4);
  Texture2D depth;
  depth.allocate(format, 4, 4);
  Framebuffer fbo;
  fbo.attach(GL_COLOR_ATTACHMENT0, colour).attach(GL_DEPTH_ATTACHMENT, depth);
  const bool complete = fbo.status() == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return complete && takeGlErrors().empty();
}

void add(CapabilityReport& report, std::string name, std::string value, bool required, bool ok) {
  report.checks.push_back({std::move(name), std::move(value), required, ok});
}

std::string yesNo(bool v) { return v ? "yes" : "no"; }

}  // namespace

bool CapabilityReport::meetsRequirements() const {
  for (const auto& c : checks)
    if (c.required && !c.ok) return false;
  return true;
}

CapabilityReport requireRendererCapabilities() {
  CapabilityReport report = probeCapabilities();
  for (const auto& c : report.checks)
    if (c.required && !c.ok) throw GlError("this GL driver cannot run the renderer: " + c.name + " is missing (" + c.value + ")");
  return report;
}

CapabilityReport probeCapabilities() {
  takeGlErrors();
  CapabilityReport r;
  r.vendor = glString(GL_VENDOR);
  r.renderer = glString(GL_RENDERER);
  r.version = glString(GL_VERSION);
  r.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  r.extensions = glExtensions();

  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  const bool isEs = r.version.rfind("OpenGL ES ", 0) == 0;
  add(r, "OpenGL ES 3.0 or later", std::to_string(major) + "." + std::to_string(minor) + (isEs ? " ES" : ""), true,
      isEs && major >= 3);

  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  add(r, "max texture size >= " + std::to_string(kRequiredMaxTextureSize), std::to_string(maxTexture), true,
      maxTexture >= kRequiredMaxTextureSize);

  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  add(r, "max viewport >= " + std::to_string(kRequiredMaxViewport) + " per axis",
      std::to_string(viewport[0]) + "x" + std::to_string(viewport[1]), true,
      viewport[0] >= kRequiredMaxViewport && viewport[1] >= kRequiredMaxViewport);

  GLfloat pointRange[2] = {0.0f, 0.0f};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointRange);
  char pointText[48];
  std::snprintf(pointText, sizeof pointText, "%g..%g", pointRange[0], pointRange[1]);
  add(r, "max point size >= 16", pointText, true, pointRange[1] >= kRequiredMaxPointSize);

  GLint range[2] = {0, 0}, precision = 0;
  glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT, range, &precision);
  add(r, "highp float in fragment shaders (>= 23 bits)", std::to_string(precision) + " bits", true,
      precision >= kRequiredHighpFloatPrecision);
  glGetShaderPrecisionFormat(GL_VERTEX_SHADER, GL_HIGH_FLOAT, range, &precision);
  add(r, "highp float in vertex shaders (>= 23 bits)", std::to_string(precision) + " bits", true,
      precision >= kRequiredHighpFloatPrecision);

  const bool r32f = colourAttachmentWorks(GL_R32F);
  add(r, "R32F colour attachment", yesNo(r32f), true, r32f);
  const bool rgba16f = colourAttachmentWorks(GL_RGBA16F);
  add(r, "RGBA16F colour attachment", yesNo(rgba16f), true, rgba16f);
  const bool r16f = colourAttachmentWorks(GL_R16F);
  add(r, "R16F colour attachment", yesNo(r16f), false, r16f);
  const bool rgba32f = colourAttachmentWorks(GL_RGBA32F);
  add(r, "RGBA32F colour attachment", yesNo(rgba32f), true, rgba32f);
  const bool depth24 = depthAttachmentWorks(GL_DEPTH_COMPONENT24);
  add(r, "DEPTH_COMPONENT24 depth texture", yesNo(depth24), true, depth24);
  const bool depth32f = depthAttachmentWorks(GL_DEPTH_COMPONENT32F);
  add(r, "DEPTH_COMPONENT32F depth texture", yesNo(depth32f), false, depth32f);

  GLint drawBuffers = 0;
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &drawBuffers);
  add(r, "max draw buffers >= 4", std::to_string(drawBuffers), true, drawBuffers >= 4);

  for (const char* ext : {"GL_OES_texture_float_linear", "GL_EXT_disjoint_timer_query", "GL_KHR_debug"}) {
    const bool has = hasGlExtension(ext);
    add(r, ext, yesNo(has), false, has);
  }
  takeGlErrors();
  return r;
}

}  // namespace sosvr::gles
