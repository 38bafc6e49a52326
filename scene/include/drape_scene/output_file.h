#pragma once
/// \file output_file.h
/// Writing result files so that a reader never sees half a file: the text goes to a temporary file in
/// the same directory, which is flushed to disk and then renamed over the destination.

#include <string>
#include <string_view>

namespace drape_scene {

/// Empty when a file can be created at path (its directory exists and accepts new files, and path is
/// not a directory); otherwise why not. Lets a program refuse a bad output path before long work.
std::string checkOutputPath(const std::string& path);

/// Writes text to path atomically (temporary file, fsync, rename). Empty on success; otherwise what
/// failed, and the temporary file is removed and path is untouched.
std::string writeFileAtomically(const std::string& path, std::string_view text);

}  // namespace drape_scene
