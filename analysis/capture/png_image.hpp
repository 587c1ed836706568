// RGBA images as PNG files (libpng). Reading uses libpng's simplified API; writing the full API,
// for the zlib compression level: capture writes one image per view, and at zlib's default (6)
// encoding took about as long as rendering. Level kDefaultPngCompression is the default because
// it was measured several times faster than level 6 for files a little larger
// (benchmarks/capture_benchmark.cpp); all levels are lossless and decode to the same pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/capture/ray_caster.hpp"

namespace osvp {

inline constexpr int kDefaultPngCompression = 1;

// 8-bit RGBA PNG bytes of the image; `compression_level` is zlib's, 0 (none) to 9 (smallest).
std::vector<std::uint8_t> encode_png(const RgbaImage& image,
                                     int compression_level = kDefaultPngCompression);
// Writes the image atomically (temporary file, then rename); throws InputError naming `path`.
void write_png(const std::string& path, const RgbaImage& image,
               int compression_level = kDefaultPngCompression);
// Reads any PNG as 8-bit RGBA; throws InputError naming `path` with libpng's message.
RgbaImage read_png(const std::string& path);

}  // namespace osvp
