#include "sosvr/platform/headless_context.hpp"

#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

HeadlessContext HeadlessContext::create(const ContextOptions& options) {
  HeadlessContext out;
  EglDisplay display = options.eglDevice >= 0 ? EglDisplay::openDevice(options.eglDevice) : EglDisplay::openHeadless();
  const bool surfaceless = display.hasExtension("EGL_KHR_surfaceless_context");
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
  const EGLConfig config =
      out.createContext(std::move(display), configAttribs, "no RGBA8 config with EGL_OPENGL_ES3_BIT on this display", options);
  if (!surfaceless) {
    const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    out.adoptSurface(eglCreatePbufferSurface(out.display().handle(), config, pbufferAttribs), "eglCreatePbufferSurface");
  }
  out.makeCurrent();
  return out;
}

}  // namespace sosvr::platform
