// The EGL implementation of GlContext: a surfaceless EGL display (EGL_MESA_platform_
// surfaceless) with a desktop-GL compatibility context drawing into a framebuffer object.
// The same llvmpipe rasteriser as OSMesa, through the API that outlives it (Mesa 25.1).
#include "gl_backends.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>

namespace fleetbed::renders {
namespace {

// GL 3.0 framebuffer-object entry points: not in GL 1.x's gl.h prototypes, so they are
// looked up once through eglGetProcAddress.
struct FramebufferFunctions {
  PFNGLGENFRAMEBUFFERSPROC gen_framebuffers = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC delete_framebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bind_framebuffer = nullptr;
  PFNGLGENRENDERBUFFERSPROC gen_renderbuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC delete_renderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bind_renderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC renderbuffer_storage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebuffer_renderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC check_framebuffer_status = nullptr;

  template <class F>
  static bool load(F& f, const char* name) {
    f = reinterpret_cast<F>(eglGetProcAddress(name));
    return f != nullptr;
  }
  bool load_all() {
    return load(gen_framebuffers, "glGenFramebuffers") &&
           load(delete_framebuffers, "glDeleteFramebuffers") &&
           load(bind_framebuffer, "glBindFramebuffer") &&
           load(gen_renderbuffers, "glGenRenderbuffers") &&
           load(delete_renderbuffers, "glDeleteRenderbuffers") &&
           load(bind_renderbuffer, "glBindRenderbuffer") &&
           load(renderbuffer_storage, "glRenderbufferStorage") &&
           load(framebuffer_renderbuffer, "glFramebufferRenderbuffer") &&
           load(check_framebuffer_status, "glCheckFramebufferStatus");
  }
};

std::string egl_error(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string(what) + " failed (EGL error " + code + ")";
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, int width, int height)
      : display_(display), context_(context), width_(width), height_(height) {}
  ~EglContext() override {
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      if (fbo_ != 0) gl_.delete_framebuffers(1, &fbo_);
      if (color_ != 0) gl_.delete_renderbuffers(1, &color_);
    }
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    // The display is shared by every context of the process: it is not terminated.
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GlBackend backend() const override { return GlBackend::egl; }

  // Creates the framebuffer object (an RGBA8 renderbuffer, no depth) the first time.
  bool make_current(std::string& error) override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      error = egl_error("eglMakeCurrent");
      return false;
    }
    if (fbo_ != 0) {
      gl_.bind_framebuffer(GL_FRAMEBUFFER, fbo_);
      return true;
    }
    if (!gl_.load_all()) {
      error = "the EGL context has no framebuffer objects (glGenFramebuffers not found)";
      return false;
    }
    gl_.gen_renderbuffers(1, &color_);
    gl_.bind_renderbuffer(GL_RENDERBUFFER, color_);
    gl_.renderbuffer_storage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    gl_.gen_framebuffers(1, &fbo_);
    gl_.bind_framebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    const GLenum status = gl_.check_framebuffer_status(GL_FRAMEBUFFER);
    error = take_gl_errors("framebuffer object");
    if (status != GL_FRAMEBUFFER_COMPLETE && error.empty())
      error = "the " + std::to_string(width_) + "x" + std::to_string(height_) +
              " framebuffer object is incomplete";
    return error.empty();
  }

  // RGBA is the renderbuffer's own layout (no conversion in glReadPixels): read it whole,
  // then drop alpha and flip rows in one pass (rgba_bottom_up_to_rgb), as OSMesa's does.
  bool read_rgb(std::vector<std::uint8_t>& rgb, std::string& error) const override {
    rgba_.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
    error = take_gl_errors("glReadPixels");
    if (!error.empty()) return false;
    detail::rgba_bottom_up_to_rgb(rgba_.data(), width_, height_, rgb);
    return true;
  }

  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string("EGL surfaceless: ") + (renderer ? renderer : "?") + ", GL " +
           (version ? version : "?");
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  int width_;
  int height_;
  FramebufferFunctions gl_;
  GLuint fbo_ = 0;
  GLuint color_ = 0;
  mutable std::vector<std::uint8_t> rgba_;  // read-back scratch, bottom row first
};

// The surfaceless display, initialised once per process.
EGLDisplay surfaceless_display(std::string& error) {
  static EGLDisplay display = EGL_NO_DISPLAY;
  static std::string init_error;
  static const bool done = [] {
    const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string client = extensions ? extensions : "";
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (client.find("EGL_MESA_platform_surfaceless") == std::string::npos || !get_display) {
      init_error =
          "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless; is "
          "libegl-mesa0 installed?)";
      return true;
    }
    display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
      init_error = egl_error("eglInitialize on the surfaceless platform");
      display = EGL_NO_DISPLAY;
    }
    return true;
  }();
  (void)done;
  if (display == EGL_NO_DISPLAY) error = init_error;
  return display;
}

}  // namespace

std::unique_ptr<GlContext> detail::create_egl_context(int width, int height, std::string& error) {
  EGLDisplay display = surfaceless_display(error);
  if (display == EGL_NO_DISPLAY) return nullptr;
  if (!eglBindAPI(EGL_OPENGL_API)) {
    error = egl_error("eglBindAPI(EGL_OPENGL_API)");
    return nullptr;
  }
  // Compatibility profile: the painter uses client-side arrays and the fixed pipeline.
  // No config: the context draws only into its framebuffer object (EGL_KHR_no_config_context).
  const EGLint attributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  EGLContext raw = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (raw == EGL_NO_CONTEXT) {
    error = egl_error("eglCreateContext (OpenGL, compatibility profile, no config)");
    return nullptr;
  }
  auto context = std::make_unique<EglContext>(display, raw, width, height);
  if (!context->make_current(error)) return nullptr;
  return context;
}

}  // namespace fleetbed::renders
