/// \file image.cpp
/// PNG through Debian's libstb, which already holds the stb_image and stb_image_write implementations.

#include "drape_render/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace drape_render {
namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string encodePng(const Image& image) {
  std::string bytes;
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != std::size_t(image.width) * image.height * 3)
    return bytes;
  if (stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 3, image.pixels.data(), image.width * 3) ==
      0)
    bytes.clear();
  return bytes;
}

bool readImageFile(const std::string& path, Image& out, std::string& error) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (data == nullptr) {
    error = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "cannot read the image");
    return false;
  }
  out.width = width;
  out.height = height;
  out.pixels.assign(data, data + std::size_t(width) * height * 3);
  stbi_image_free(data);
  return true;
}

}  // namespace drape_render
