#pragma once
/// \file gl_context.h
/// An off-screen OpenGL context (compatibility profile, RGBA 8 bits per channel). The
/// drawing code only sees this interface, so that the OSMesa implementation (gone from
/// Mesa 25.1 onward) can be joined by an EGL-surfaceless one without touching it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fleetbed::renders {

/// An off-screen framebuffer of a fixed size with a GL context drawing into it.
/// Create one per run and reuse it for every frame: creation is the expensive part.
class GlContext {
 public:
  virtual ~GlContext() = default;

  /// Framebuffer size, pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;

  /// Makes this context current on the calling thread. Returns false (and fills `error`)
  /// on failure.
  virtual bool make_current(std::string& error) = 0;

  /// A short description for messages, e.g. "OSMesa 22.3 (llvmpipe)".
  virtual std::string description() const = 0;

  /// Reads the finished frame as tightly packed RGB, top row first, into `rgb` (resized
  /// to width * height * 3). The default uses read_framebuffer_rgb(); a context whose
  /// framebuffer lives in client memory may copy it directly.
  virtual bool read_rgb(std::vector<std::uint8_t>& rgb, std::string& error) const;
};

/// Creates the best available off-screen context of `width` x `height` pixels (today:
/// OSMesa) and makes it current. Returns nullptr and fills `error` on failure.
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
