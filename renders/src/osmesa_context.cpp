// The OSMesa implementation of GlContext: Mesa's software rasteriser (llvmpipe) drawing
// into a buffer in our memory. No display, no GPU.
#include "gl_backends.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

namespace fleetbed::renders {
namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(OSMesaContext context, int width, int height)
      : context_(context),
        width_(width),
        height_(height),
        buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {}
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GlBackend backend() const override { return GlBackend::osmesa; }

  bool make_current(std::string& error) override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      error = "OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
              std::to_string(height_) + " buffer";
      return false;
    }
    return true;
  }

  // OSMesa draws into buffer_ (RGBA, bottom row first): after glFinish, drop alpha and
  // flip rows in one pass instead of going through glReadPixels.
  bool read_rgb(std::vector<std::uint8_t>& rgb, std::string& error) const override {
    glFinish();
    error = take_gl_errors("glFinish");
    if (!error.empty()) return false;
    detail::rgba_bottom_up_to_rgb(buffer_.data(), width_, height_, rgb);
    return true;
  }

  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string("OSMesa: ") + (renderer ? renderer : "?") + ", GL " +
           (version ? version : "?");
  }

 private:
  OSMesaContext context_;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;  // RGBA, bottom row first; OSMesa draws into it
};

}  // namespace

std::unique_ptr<GlContext> detail::create_osmesa_context(int width, int height,
                                                         std::string& error) {
  // Compatibility profile: the painter uses client-side arrays and the fixed pipeline.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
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

}  // namespace fleetbed::renders
