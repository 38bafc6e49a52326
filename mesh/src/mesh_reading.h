#pragma once
// The readers behind loadMeshFile, one per format, and the checks they share.

#include <string>
#include <string_view>

#include "drape_mesh/mesh_file.h"

namespace drape_mesh {

// Each fills mesh from a file's bytes or returns what is wrong (without the file name, which
// loadMeshFile adds). folder is where a glTF file's external buffers are; empty: none may be read.
std::string readObj(std::string_view bytes, MeshData& mesh);
std::string readGltf(std::string_view bytes, bool binary, const std::string& folder, MeshData& mesh);

// What is wrong with a mesh a reader produced (indices out of range, non-finite positions, no
// triangle), or "".
std::string checkMeshData(const MeshData& mesh);

}  // namespace drape_mesh
