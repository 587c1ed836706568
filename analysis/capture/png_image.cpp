#include "analysis/capture/png_image.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"

namespace osvp {
namespace {

void check_size(const RgbaImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() !=
          4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("RgbaImage: pixel buffer does not match its size");
}

}  // namespace

// The full libpng API reports errors by longjmp to the setjmp below; only C objects and the
// vector (created before setjmp, appended to by the write callback) live across it.
std::vector<std::uint8_t> encode_png(const RgbaImage& image, int compression_level) {
  check_size(image);
  if (compression_level < 0 || compression_level > 9)
    throw std::invalid_argument("encode_png: the compression level must be in [0, 9]");
  std::vector<std::uint8_t> bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) throw InputError("cannot encode PNG: out of memory");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw InputError("cannot encode PNG: libpng failed");
  }
  png_set_write_fn(
      png, &bytes,
      [](png_structp p, png_bytep data, png_size_t size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(p));
        out->insert(out->end(), data, data + size);
      },
      nullptr);
  png_set_compression_level(png, compression_level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  const std::size_t stride = 4 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.pixels.data() + static_cast<std::size_t>(y) * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

void write_png(const std::string& path, const RgbaImage& image, int compression_level) {
  const std::vector<std::uint8_t> bytes = encode_png(image, compression_level);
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
