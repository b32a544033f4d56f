#include "reliefseg/core/png.h"

#include <fmt/format.h>
#include <png.h>

#include <string>
#include <vector>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"

namespace reliefseg {

namespace {

/// Encodes rows of `bytes_per_row` bytes (16-bit samples big-endian, as PNG stores them) into a
/// PNG in memory.
std::string encode(int width, int height, int depth, int colour,
                   const std::vector<std::uint8_t>& bytes, std::size_t bytes_per_row) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw IoError("PNG: out of memory");
  }
  std::string out;
  // libpng reports errors by a longjmp back here: no object with a destructor is made after
  // this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw IoError("PNG: the image could not be encoded");
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t size) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<char*>(data), size);
      },
      nullptr);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), depth, colour,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < height; ++row) {
    png_write_row(png, bytes.data() + std::size_t(row) * bytes_per_row);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void check_size(const std::filesystem::path& path, int width, int height, std::size_t samples,
                std::size_t given) {
  if (width <= 0 || height <= 0 || given != samples) {
    throw InvalidInput(
        fmt::format("{}: {} samples for a {} x {} image", path.string(), given, width, height));
  }
}

}  // namespace

void write_png16(const std::filesystem::path& path, int width, int height,
                 std::span<const std::uint16_t> pixels) {
  check_size(path, width, height, std::size_t(width) * std::size_t(height), pixels.size());
  std::vector<std::uint8_t> bytes(2 * pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    bytes[2 * i] = std::uint8_t(pixels[i] >> 8);
    bytes[2 * i + 1] = std::uint8_t(pixels[i] & 0xff);
  }
  write_file_atomically(
      path, encode(width, height, 16, PNG_COLOR_TYPE_GRAY, bytes, 2 * std::size_t(width)));
}

void write_png8(const std::filesystem::path& path, int width, int height, int channels,
                std::span<const std::uint8_t> pixels) {
  if (channels != 1 && channels != 3) {
    throw InvalidInput(fmt::format("{}: {} channels (1 or 3)", path.string(), channels));
  }
  check_size(path, width, height, std::size_t(width) * std::size_t(height) * std::size_t(channels),
             pixels.size());
  const std::vector<std::uint8_t> bytes(pixels.begin(), pixels.end());
  write_file_atomically(
      path, encode(width, height, 8, channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
                   bytes, std::size_t(width) * std::size_t(channels)));
}

}  // namespace reliefseg
