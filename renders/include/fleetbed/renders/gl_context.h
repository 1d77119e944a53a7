#pragma once
/// \file gl_context.h
/// An off-screen OpenGL context (compatibility profile, RGBA 8 bits per channel). The
/// drawing code only sees this interface. Two implementations, each compiled in when its
/// library is found at configure time: OSMesa (Mesa's off-screen library, gone from Mesa
/// 25.1 onward; the default) and a surfaceless EGL context drawing into a framebuffer
/// object. Both run on Mesa's llvmpipe: no display, no GPU.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fleetbed::renders {

/// Which library creates the GL context.
enum class GlBackend {
  osmesa,  ///< OSMesaCreateContextAttribs, drawing into a buffer in our memory
  egl,     ///< EGL on EGL_PLATFORM_SURFACELESS_MESA, drawing into a framebuffer object
};

/// "osmesa" or "egl": the spelling of `--gl` and FLEETBED_GL.
const char* gl_backend_name(GlBackend backend);

/// Parses "osmesa" or "egl" (exact, lower case). Returns false on other text.
bool parse_gl_backend(const std::string& text, GlBackend& backend);

/// True if `backend` was compiled into this build (its library was found by CMake).
bool gl_backend_available(GlBackend backend);

/// The backend used when none is asked for: OSMesa when this build has it, else EGL.
GlBackend default_gl_backend();

/// An off-screen framebuffer of a fixed size with a GL context drawing into it.
/// Create one per run and reuse it for every frame: creation is the expensive part.
class GlContext {
 public:
  virtual ~GlContext() = default;

  /// Framebuffer size, pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;

  /// The library behind this context.
  virtual GlBackend backend() const = 0;

  /// Makes this context current on the calling thread. Returns false (and fills `error`)
  /// on failure.
  virtual bool make_current(std::string& error) = 0;

  /// A short description for messages, e.g. "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits),
  /// GL 4.5 (Compatibility Profile) Mesa 22.3.6".
  virtual std::string description() const = 0;

  /// Reads the finished frame as tightly packed RGB, top row first, into `rgb` (resized
  /// to width * height * 3). The default uses read_framebuffer_rgb(); a context whose
  /// framebuffer lives in client memory may copy it directly.
  virtual bool read_rgb(std::vector<std::uint8_t>& rgb, std::string& error) const;
};

/// Creates an off-screen context of `width` x `height` pixels with `backend` and makes it
/// current. Returns nullptr and fills `error` on failure, among them a backend this build
/// does not have (the message says which it has).
std::unique_ptr<GlContext> create_offscreen_context(GlBackend backend, int width, int height,
                                                    std::string& error);

/// The same with default_gl_backend().
std::unique_ptr<GlContext> create_offscreen_context(int width, int height, std::string& error);

/// Reads the current framebuffer of `context` with glReadPixels as tightly packed RGB, top
/// row first (GL's origin is bottom-left, so rows are flipped here). Calls glFinish first.
/// `rgb` is resized to width * height * 3. Returns false (and fills `error`) on a GL error.
/// Works for any context; GlContext::read_rgb() may be faster.
bool read_framebuffer_rgb(const GlContext& context, std::vector<std::uint8_t>& rgb,
                          std::string& error);

/// Drains glGetError(); returns "" when there was none, else the names of the errors
/// prefixed by `where`.
std::string take_gl_errors(const char* where);

}  // namespace fleetbed::renders
