// Choosing a GL context: which backends this build has, and creating one of them.
#include "gl_backends.h"

namespace fleetbed::renders {

const char* gl_backend_name(GlBackend backend) {
  return backend == GlBackend::egl ? "egl" : "osmesa";
}

bool parse_gl_backend(const std::string& text, GlBackend& backend) {
  if (text == "osmesa") {
    backend = GlBackend::osmesa;
    return true;
  }
  if (text == "egl") {
    backend = GlBackend::egl;
    return true;
  }
  return false;
}

bool gl_backend_available(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa:
#ifdef FLEETBED_HAVE_OSMESA
      return true;
#else
      return false;
#endif
    case GlBackend::egl:
#ifdef FLEETBED_HAVE_EGL
      return true;
#else
      return false;
#endif
  }
  return false;
}

GlBackend default_gl_backend() {
  return gl_backend_available(GlBackend::osmesa) ? GlBackend::osmesa : GlBackend::egl;
}

namespace detail {

void rgba_bottom_up_to_rgb(const std::uint8_t* rgba, int width, int height,
                           std::vector<std::uint8_t>& rgb) {
  const size_t w = static_cast<size_t>(width), h = static_cast<size_t>(height);
  rgb.resize(w * h * 3);
  for (size_t row = 0; row < h; ++row) {
    const std::uint8_t* src = rgba + (h - 1 - row) * w * 4;
    std::uint8_t* dst = rgb.data() + row * w * 3;
    for (size_t x = 0; x < w; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
}

bool valid_context_size(int width, int height, std::string& error) {
  if (width > 0 && height > 0 && width <= 16384 && height <= 16384) return true;
  error = "invalid frame size " + std::to_string(width) + "x" + std::to_string(height);
  return false;
}

}  // namespace detail

std::unique_ptr<GlContext> create_offscreen_context(GlBackend backend, int width, int height,
                                                    std::string& error) {
  if (!detail::valid_context_size(width, height, error)) return nullptr;
  switch (backend) {
    case GlBackend::osmesa:
#ifdef FLEETBED_HAVE_OSMESA
      return detail::create_osmesa_context(width, height, error);
#else
      break;
#endif
    case GlBackend::egl:
#ifdef FLEETBED_HAVE_EGL
      return detail::create_egl_context(width, height, error);
#else
      break;
#endif
  }
  const GlBackend other = backend == GlBackend::egl ? GlBackend::osmesa : GlBackend::egl;
  error = std::string("this build has no ") + gl_backend_name(backend) +
          " GL context (its library was not found when fleetbed was configured); it has " +
          gl_backend_name(other);
  return nullptr;
}

std::unique_ptr<GlContext> create_offscreen_context(int width, int height, std::string& error) {
  return create_offscreen_context(default_gl_backend(), width, height, error);
}

}  // namespace fleetbed::renders
