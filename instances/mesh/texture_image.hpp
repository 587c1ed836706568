// Decoding the images a mesh file's materials refer to into TextureImage (triangle_mesh.hpp).
//
// PNG only (libpng's simplified API, any bit depth and colour type, converted to 8-bit RGB; alpha
// is dropped: the renderer draws opaque surfaces). Other formats are recognized by their first
// bytes so the caller can say what was not decoded.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "instances/mesh/triangle_mesh.hpp"

namespace osvp {

enum class ImageFormat { kPng, kJpeg, kOther };
ImageFormat image_format_of(const std::uint8_t* bytes, std::size_t size);

// Throws InputError naming `source` if the bytes are not a PNG libpng can decode.
TextureImage decode_png_texture(const std::uint8_t* bytes, std::size_t size,
                                const std::string& source);

}  // namespace osvp
