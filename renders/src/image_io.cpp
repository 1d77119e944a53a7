#include "fleetbed/renders/image_io.h"

#include "fleetbed/record/files.h"

#include <stdexcept>

// The one translation unit that holds stb_image_write's implementation.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>

namespace fleetbed::renders {
namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encode_png(int width, int height, const std::vector<std::uint8_t>& rgb) {
  std::vector<std::uint8_t> png;
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3)
    return png;
  // stb keeps the level in a global: set it once (thread-safe static initialisation),
  // since frames are encoded on several threads at once.
  static const bool level_set = (stbi_write_png_compression_level = kPngCompressionLevel, true);
  (void)level_set;
  png.reserve(rgb.size() / 8);
  if (stbi_write_png_to_func(append_bytes, &png, width, height, 3, rgb.data(), width * 3) == 0)
    png.clear();
  return png;
}

void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb) {
  const std::vector<std::uint8_t> png = encode_png(width, height, rgb);
  if (png.empty()) throw std::runtime_error("cannot encode PNG " + path);
  write_file_atomic(path, std::string(png.begin(), png.end()));
}

}  // namespace fleetbed::renders
