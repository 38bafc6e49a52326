#pragma once
// The readers behind loadMeshFile, one per format, and the checks they share.

#include <string>

#include "drape_mesh/mesh_file.h"

namespace drape_mesh {

// Each fills mesh or returns what is wrong (without the file name, which loadMeshFile adds).
std::string readObj(const std::string& path, MeshData& mesh);
std::string readGltf(const std::string& path, bool binary, MeshData& mesh);

// What is wrong with a mesh a reader produced (indices out of range, non-finite positions, no
// triangle), or "".
std::string checkMeshData(const MeshData& mesh);

}  // namespace drape_mesh
