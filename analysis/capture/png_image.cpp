#include "analysis/capture/png_image.hpp"

#include <png.h>

#include <cstring>

#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"

namespace osvp {
namespace {

png_image rgba_description(const RgbaImage& image) {
  png_image description;
  std::memset(&description, 0, sizeof description);
  description.version = PNG_IMAGE_VERSION;
  description.width = static_cast<png_uint_32>(image.width);
  description.height = static_cast<png_uint_32>(image.height);
  description.format = PNG_FORMAT_RGBA;
  return description;
}

void check_size(const RgbaImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() !=
          4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("RgbaImage: pixel buffer does not match its size");
}

}  // namespace

std::vector<std::uint8_t> encode_png(const RgbaImage& image) {
  check_size(image);
  png_image description = rgba_description(image);
  png_alloc_size_t size = 0;
  // First call measures, second writes.
  if (!png_image_write_to_memory(&description, nullptr, &size, 0, image.pixels.data(), 0, nullptr))
    throw InputError(std::string("cannot encode PNG: ") + description.message);
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&description, bytes.data(), &size, 0, image.pixels.data(), 0,
                                 nullptr))
    throw InputError(std::string("cannot encode PNG: ") + description.message);
  bytes.resize(size);
  return bytes;
}

void write_png(const std::string& path, const RgbaImage& image) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  AtomicFile out(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), out.file()) != bytes.size())
    throw InputError(path, 0, std::string("cannot write: ") + std::strerror(errno));
  out.commit();
}

RgbaImage read_png(const std::string& path) {
  png_image description;
  std::memset(&description, 0, sizeof description);
  description.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&description, path.c_str()))
    throw InputError(path, 0, std::string("cannot read PNG: ") + description.message);
  description.format = PNG_FORMAT_RGBA;
  RgbaImage image;
  image.width = static_cast<int>(description.width);
  image.height = static_cast<int>(description.height);
  image.pixels.resize(PNG_IMAGE_SIZE(description));
  if (!png_image_finish_read(&description, nullptr, image.pixels.data(), 0, nullptr)) {
    png_image_free(&description);
    throw InputError(path, 0, std::string("cannot read PNG: ") + description.message);
  }
  return image;
}

}  // namespace osvp
