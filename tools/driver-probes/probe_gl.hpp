#pragma once
// What the driver probes share, with no sosvr code (so that a driver bug they show is the driver's): a surfaceless
// EGL display with a current OpenGL ES 3 context, and an R32UI target with a program bound, torn down in order.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstdio>

namespace probe {

class Gl {
 public:
  /// Opens the context and prints GL_RENDERER and GL_VERSION on the first line; ok() is false (and one line on
  /// stderr names `probe`) when no GLES 3 context can be had.
  explicit Gl(const char* probe) {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    display_ = getPlatformDisplay ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr) : EGL_NO_DISPLAY;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr)) {
      std::fprintf(stderr, "%s: no surfaceless EGL display\n", probe);
      display_ = EGL_NO_DISPLAY;
      return;
    }
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config;
    EGLint configs = 0;
    eglChooseConfig(display_, configAttributes, &config, 1, &configs);
    eglBindAPI(EGL_OPENGL_ES_API);
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
    context_ = configs ? eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes) : EGL_NO_CONTEXT;
    if (context_ == EGL_NO_CONTEXT || !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      std::fprintf(stderr, "%s: no OpenGL ES 3 context\n", probe);
      return;
    }
    std::printf("%s, %s\n", glGetString(GL_RENDERER), glGetString(GL_VERSION));
    ok_ = true;
  }
  ~Gl() {
    if (ok_) {
      glDeleteProgram(program_);
      glDeleteVertexArrays(1, &vao_);
      glDeleteFramebuffers(1, &framebuffer_);
      glDeleteTextures(1, &texture_);
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
  }
  Gl(const Gl&) = delete;
  Gl& operator=(const Gl&) = delete;
  bool ok() const { return ok_; }

  /// A size x size R32UI target bound as the framebuffer and viewport, a vertex array, and the program of the two
  /// sources linked and in use (a compile error goes to stderr); returns the program.
  GLuint bindTargetAndProgram(int size, const char* vertex, const char* fragment) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, size, size);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glViewport(0, 0, size, size);
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    program_ = link(vertex, fragment);
    glUseProgram(program_);
    return program_;
  }

  /// The program of the two sources, linked (a compile error goes to stderr); the caller deletes it.
  static GLuint link(const char* vertex, const char* fragment) {
    const GLuint program = glCreateProgram();
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    return program;
  }

 private:
  static GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint compiled = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (!compiled) {
      char log[1024];
      glGetShaderInfoLog(shader, sizeof log, nullptr, log);
      std::fprintf(stderr, "shader: %s\n", log);
    }
    return shader;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint texture_ = 0, framebuffer_ = 0, vao_ = 0, program_ = 0;
  bool ok_ = false;
};

}  // namespace probe
