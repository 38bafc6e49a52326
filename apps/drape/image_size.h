#pragma once
/// \file image_size.h
/// The --size WxH option of `drape render` and `drape demo`.

#include <CLI/CLI.hpp>
#include <string>

namespace drape_cli {

/// Smallest and largest accepted width or height, pixels.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 8192;

/// Reads "1280x720" into width and height; false unless both are whole numbers in
/// [kMinImageSide, kMaxImageSide] and nothing else is in the text.
bool parseImageSize(const std::string& text, int& width, int& height);

/// A CLI11 check that the text is a size parseImageSize accepts.
CLI::Validator imageSizeValidator();

}  // namespace drape_cli
