#include "scene_list.h"

#include <algorithm>
#include <system_error>

namespace drape_demo {

namespace fs = std::filesystem;

fs::path findScenesDirectory(const fs::path& fallback) {
  std::error_code error;
  const fs::path local = "scenes";
  return fs::is_directory(local, error) ? local : fallback;
}

std::vector<std::string> listScenes(const fs::path& directory) {
  std::vector<std::string> scenes;
  std::error_code error;
  // The error_code overloads: an unreadable directory is an empty menu, not an exception.
  for (fs::directory_iterator entry(directory, error), end; !error && entry != end; entry.increment(error)) {
    if (entry->path().extension() == ".json" && entry->is_regular_file(error))
      scenes.push_back((directory / entry->path().filename()).string());
  }
  std::sort(scenes.begin(), scenes.end(),
            [](const std::string& a, const std::string& b) { return fs::path(a).filename() < fs::path(b).filename(); });
  return scenes;
}

int findScene(const std::vector<std::string>& scenes, const std::string& path) {
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    std::error_code error;
    if (scenes[i] == path || fs::equivalent(scenes[i], path, error)) return static_cast<int>(i);
  }
  return -1;
}

std::string sceneLabel(const std::string& path) { return fs::path(path).stem().string(); }

}  // namespace drape_demo
