#pragma once
// The constructors of the GL contexts compiled into this build (private to renders): each
// is defined by its own file, osmesa_context.cpp or egl_context.cpp.

#include "fleetbed/renders/gl_context.h"

#include <cstdint>
#include <vector>

namespace fleetbed::renders::detail {

/// Checks the frame size shared by every backend: 1 to 16384 px per side.
bool valid_context_size(int width, int height, std::string& error);

/// Converts a frame read back from GL (RGBA, bottom row first, rows packed) into RGB, top
/// row first: what GlContext::read_rgb() returns, for every backend.
void rgba_bottom_up_to_rgb(const std::uint8_t* rgba, int width, int height,
                           std::vector<std::uint8_t>& rgb);

#ifdef FLEETBED_HAVE_OSMESA
std::unique_ptr<GlContext> create_osmesa_context(int width, int height, std::string& error);
#endif
#ifdef FLEETBED_HAVE_EGL
std::unique_ptr<GlContext> create_egl_context(int width, int height, std::string& error);
#endif

}  // namespace fleetbed::renders::detail
