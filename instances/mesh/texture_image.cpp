#include "instances/mesh/texture_image.hpp"

#include <png.h>

#include <cstring>

#include "instances/base/error.hpp"

namespace osvp {

ImageFormat image_format_of(const std::uint8_t* bytes, std::size_t size) {
  static constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(bytes, kPngSignature, 8) == 0) return ImageFormat::kPng;
  if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff)
    return ImageFormat::kJpeg;
  return ImageFormat::kOther;
}

TextureImage decode_png_texture(const std::uint8_t* bytes, std::size_t size,
                                const std::string& source) {
  png_image description;
  std::memset(&description, 0, sizeof description);
  description.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&description, bytes, size))
    throw InputError(source, 0, std::string("cannot read PNG texture: ") + description.message);
  // A texture larger than 2^28 texels (1 GiB of RGB bytes) is not a plausible mesh texture.
  if (static_cast<std::uint64_t>(description.width) * description.height > (1u << 28)) {
    png_image_free(&description);
    throw InputError(source, 0, "the PNG texture is too large");
  }
  // Read as RGBA and drop the alpha: asking libpng for RGB would composite onto black.
  description.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(description));
  if (!png_image_finish_read(&description, nullptr, rgba.data(), 0, nullptr)) {
    png_image_free(&description);
    throw InputError(source, 0, std::string("cannot read PNG texture: ") + description.message);
  }
  TextureImage texture;
  texture.width = static_cast<int>(description.width);
  texture.height = static_cast<int>(description.height);
  texture.source = source;
  texture.rgb.resize(3 * (rgba.size() / 4));
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i)
    for (std::size_t c = 0; c < 3; ++c) texture.rgb[3 * i + c] = rgba[4 * i + c];
  return texture;
}

}  // namespace osvp
