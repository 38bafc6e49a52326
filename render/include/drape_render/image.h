#pragma once
/// \file image.h
/// RGB images, PNG encoding and decoding (stb_image_write and stb_image from Debian's libstb).

#include <cstdint>
#include <string>
#include <vector>

namespace drape_render {

/// 8-bit RGB pixels, rows top to bottom.
struct Image {
  int width = 0;                     ///< pixels
  int height = 0;                    ///< pixels
  std::vector<std::uint8_t> pixels;  ///< width * height * 3 bytes: r, g, b

  /// Pointer to the pixel at column x, row y (0 is the top row).
  const std::uint8_t* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * 3; }
};

/// The image as PNG file bytes; empty if encoding failed.
std::string encodePng(const Image& image);

/// Reads a PNG (or any format stb_image reads) into an RGB image. On failure returns false and sets
/// error to "<path>: <why>".
bool readImageFile(const std::string& path, Image& out, std::string& error);

}  // namespace drape_render
