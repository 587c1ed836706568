#include "instances/mesh/texture_image.hpp"

#include <png.h>
#include <stb_image.h>

#include <cstring>
#include <limits>
#include <memory>

#include "instances/base/error.hpp"

namespace osvp {

namespace {

// A texture larger than 2^28 texels (1 GiB of RGB bytes) is not a plausible mesh texture.
constexpr std::uint64_t kMaxTexels = std::uint64_t{1} << 28;

bool is_png(const std::uint8_t* bytes, std::size_t size) {
  static constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return size >= 8 && std::memcmp(bytes, kPngSignature, 8) == 0;
}

}  // namespace

TextureImage decode_png_texture(const std::uint8_t* bytes, std::size_t size,
                                const std::string& source) {
  png_image description;
  std::memset(&description, 0, sizeof description);
  description.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&description, bytes, size))
    throw InputError(source, 0, std::string("cannot read PNG texture: ") + description.message);
  if (static_cast<std::uint64_t>(description.width) * description.height > kMaxTexels) {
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

TextureImage decode_texture(const std::uint8_t* bytes, std::size_t size,
                            const std::string& source) {
  if (is_png(bytes, size)) return decode_png_texture(bytes, size, source);
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError(source, 0, "the texture file is too large");
  int width = 0, height = 0, channels = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> texels(
      stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 3),
      stbi_image_free);
  if (!texels)
    throw InputError(
        source, 0,
        std::string("cannot decode the texture (stb_image: ") + stbi_failure_reason() + ")");
  if (width < 1 || height < 1 ||
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > kMaxTexels)
    throw InputError(source, 0, "the texture is empty or too large");
  TextureImage texture;
  texture.width = width;
  texture.height = height;
  texture.source = source;
  texture.rgb.assign(texels.get(), texels.get() + 3 * static_cast<std::size_t>(width) *
                                                      static_cast<std::size_t>(height));
  return texture;
}

}  // namespace osvp
