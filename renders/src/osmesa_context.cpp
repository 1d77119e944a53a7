// The OSMesa implementation of GlContext: Mesa's software rasteriser (llvmpipe) drawing
// into a buffer in our memory. No display, no GPU.
#include "fleetbed/renders/gl_context.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstring>

namespace fleetbed::renders {
namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(OSMesaContext context, int width, int height)
      : context_(context), width_(width), height_(height),
        buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {}
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }

  bool make_current(std::string& error) override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      error = "OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" + std::to_string(height_) +
              " buffer";
      return false;
    }
    return true;
  }

  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string("OSMesa: ") + (renderer ? renderer : "?") + ", GL " + (version ? version : "?");
  }

 private:
  OSMesaContext context_;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;  // RGBA, bottom row first; OSMesa draws into it
};

}  // namespace

std::unique_ptr<GlContext> create_offscreen_context(int width, int height, std::string& error) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    error = "invalid frame size " + std::to_string(width) + "x" + std::to_string(height);
    return nullptr;
  }
  // Compatibility profile: the painter uses client-side arrays and the fixed pipeline.
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                            OSMESA_STENCIL_BITS, 0,           OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,          0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attributes, nullptr);
  if (raw == nullptr) raw = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (raw == nullptr) {
    error = "cannot create an OSMesa context (is libOSMesa installed?)";
    return nullptr;
  }
  auto context = std::make_unique<OsmesaContext>(raw, width, height);
  if (!context->make_current(error)) return nullptr;
  return context;
}

bool read_framebuffer_rgb(const GlContext& context, std::vector<std::uint8_t>& rgb, std::string& error) {
  const int w = context.width();
  const int h = context.height();
  const size_t row_bytes = static_cast<size_t>(w) * 3;
  rgb.resize(row_bytes * static_cast<size_t>(h));
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Read bottom-up into the buffer, then flip in place: row 0 of `rgb` is the top.
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  error = take_gl_errors("glReadPixels");
  if (!error.empty()) return false;
  std::vector<std::uint8_t> row(row_bytes);
  for (int top = 0, bottom = h - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = rgb.data() + row_bytes * static_cast<size_t>(top);
    std::uint8_t* b = rgb.data() + row_bytes * static_cast<size_t>(bottom);
    std::memcpy(row.data(), a, row_bytes);
    std::memcpy(a, b, row_bytes);
    std::memcpy(b, row.data(), row_bytes);
  }
  return true;
}

std::string take_gl_errors(const char* where) {
  std::string errors;
  for (int guard = 0; guard < 16; ++guard) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    const char* name = "unknown GL error";
    switch (e) {
      case GL_INVALID_ENUM: name = "GL_INVALID_ENUM"; break;
      case GL_INVALID_VALUE: name = "GL_INVALID_VALUE"; break;
      case GL_INVALID_OPERATION: name = "GL_INVALID_OPERATION"; break;
      case GL_STACK_OVERFLOW: name = "GL_STACK_OVERFLOW"; break;
      case GL_STACK_UNDERFLOW: name = "GL_STACK_UNDERFLOW"; break;
      case GL_OUT_OF_MEMORY: name = "GL_OUT_OF_MEMORY"; break;
      default: break;
    }
    errors += errors.empty() ? std::string(where) + ": " : std::string(", ");
    errors += name;
  }
  return errors;
}

}  // namespace fleetbed::renders
