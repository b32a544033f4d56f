#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

namespace reliefseg {

/// Writes a greyscale PNG of 16 bits a pixel (libpng), rows top first; atomically.
/// \throw InvalidInput if the pixels are not width x height; IoError if it cannot be written.
void write_png16(const std::filesystem::path& path, int width, int height,
                 std::span<const std::uint16_t> pixels);

/// Writes an 8-bit PNG of `channels` channels a pixel (1 grey, 3 RGB), rows top first;
/// atomically. \throw InvalidInput if the pixels are not width x height x channels.
void write_png8(const std::filesystem::path& path, int width, int height, int channels,
                std::span<const std::uint8_t> pixels);

}  // namespace reliefseg
