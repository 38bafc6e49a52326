/// \file image_size.cpp
/// Parsing WxH.

#include "image_size.h"

#include <charconv>

namespace drape_cli {
namespace {

/// Reads digits from [first, last) into value; returns where it stopped, or nullptr.
const char* readSide(const char* first, const char* last, int& value) {
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end == first) return nullptr;
  return end;
}

}  // namespace

bool parseImageSize(const std::string& text, int& width, int& height) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first == last || *first == '-' || *first == '+') return false;
  const char* x = readSide(first, last, width);
  if (x == nullptr || x == last || (*x != 'x' && *x != 'X')) return false;
  if (x + 1 == last || x[1] == '-' || x[1] == '+') return false;
  const char* end = readSide(x + 1, last, height);
  if (end != last) return false;
  return width >= kMinImageSide && width <= kMaxImageSide && height >= kMinImageSide && height <= kMaxImageSide;
}

CLI::Validator imageSizeValidator() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        int width = 0, height = 0;
        if (parseImageSize(text, width, height)) return "";
        return "expected WxH with whole numbers from " + std::to_string(kMinImageSide) + " to " +
               std::to_string(kMaxImageSide) + " (such as 1280x720), got '" + text + "'";
      },
      "WxH");
}

}  // namespace drape_cli
