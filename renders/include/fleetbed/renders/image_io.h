#pragma once
/// \file image_io.h
/// PNG files through stb_image_write, written atomically (temporary name, then rename).

#include <cstdint>
#include <string>
#include <vector>

namespace fleetbed::renders {

/// PNG compression level used by encode_png (zlib 0-9). Low levels are much faster and
/// still small for flat-coloured scenes.
constexpr int kPngCompressionLevel = 2;

/// Encodes tightly packed RGB, top row first, as PNG bytes. Empty on failure.
std::vector<std::uint8_t> encode_png(int width, int height, const std::vector<std::uint8_t>& rgb);

/// Writes `rgb` (width x height, RGB, top row first) as a PNG at `path` atomically.
/// Throws std::runtime_error naming the path on failure.
void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb);

}  // namespace fleetbed::renders
