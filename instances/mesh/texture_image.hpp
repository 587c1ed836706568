// Decoding the images a mesh file's materials refer to into TextureImage (triangle_mesh.hpp).
//
// PNG through libpng's simplified API (any bit depth and colour type); JPEG (baseline and
// progressive), TGA, BMP, GIF (first frame), PSD, PNM and HDR through stb_image (Debian's
// libstb). Every texture becomes 8-bit RGB with row 0 at the top; alpha is dropped: the renderer
// draws opaque surfaces.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "instances/mesh/triangle_mesh.hpp"

namespace osvp {

// Throws InputError naming `source` if the bytes are not a PNG libpng can decode.
TextureImage decode_png_texture(const std::uint8_t* bytes, std::size_t size,
                                const std::string& source);

// Any of the formats above (PNG by its signature, the others as stb_image recognizes them).
// Throws InputError naming `source` and the decoder's reason if none can decode the bytes.
TextureImage decode_texture(const std::uint8_t* bytes, std::size_t size, const std::string& source);

}  // namespace osvp
