// RGBA images as PNG files (libpng's simplified API, which reports errors without longjmp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/capture/ray_caster.hpp"

namespace osvp {

// 8-bit RGBA PNG bytes of the image.
std::vector<std::uint8_t> encode_png(const RgbaImage& image);
// Writes the image atomically (temporary file, then rename); throws InputError naming `path`.
void write_png(const std::string& path, const RgbaImage& image);
// Reads any PNG as 8-bit RGBA; throws InputError naming `path` with libpng's message.
RgbaImage read_png(const std::string& path);

}  // namespace osvp
