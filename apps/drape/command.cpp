/// \file command.cpp
/// Helpers shared by the sub-commands.

#include "command.h"

#include "drape_scene/output_file.h"

namespace drape_cli {

bool outputPathUsable(const char* option, const std::string& path) {
  const std::string problem = drape_scene::checkOutputPath(path);
  if (problem.empty()) return true;
  printError(std::string(option) + ": " + problem);
  return false;
}

}  // namespace drape_cli
