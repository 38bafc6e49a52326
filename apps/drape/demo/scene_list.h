#pragma once
/// \file scene_list.h
/// The scenes the demo offers: every *.json file of the scenes directory, sorted by name.

#include <filesystem>
#include <string>
#include <vector>

namespace drape_demo {

/// The directory the demo takes its scenes from: "scenes" in the current directory when there is
/// one (running from the repository), otherwise fallback (the installed or built-in location).
std::filesystem::path findScenesDirectory(const std::filesystem::path& fallback);

/// The scene files of a directory (regular files ending in ".json"), sorted by file name; empty
/// when the directory cannot be read. Paths are directory / name.
std::vector<std::string> listScenes(const std::filesystem::path& directory);

/// The index in scenes of the file that path names (compared as files, so "./scenes/x.json" and
/// "scenes/x.json" match); -1 when none does.
int findScene(const std::vector<std::string>& scenes, const std::string& path);

/// The short name of a scene for menus: its file name without ".json" ("hanging").
std::string sceneLabel(const std::string& path);

}  // namespace drape_demo
