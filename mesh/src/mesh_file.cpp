#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "mesh_reading.h"

namespace drape_mesh {

std::string checkMeshData(const MeshData& mesh) {
  if (mesh.triangles.empty()) return "the file has no triangle";
  for (const drape::Vec3& p : mesh.positions) {
    if (!drape::isFinite(p)) return "a vertex position is not finite";
  }
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    if (mesh.triangles[k] >= mesh.positions.size()) {
      return "triangle " + std::to_string(k / 3) + " names vertex " + std::to_string(mesh.triangles[k]) +
             ", but there are " + std::to_string(mesh.positions.size()) + " vertices";
    }
  }
  for (float w : mesh.pinWeights) {
    if (!std::isfinite(w)) return "a pin weight is not finite";
  }
  return "";
}

namespace {

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

MeshLoad loadMeshFile(const std::string& path) {
  MeshLoad load;
  auto failed = [&](const std::string& what) {
    load.error = path + ": " + what;
    return load;
  };
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return failed("cannot read the mesh file (not a regular file)");
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error) return failed("cannot read the mesh file (" + error.message() + ")");
  if (bytes > kMostMeshBytes) return failed("the mesh file is larger than 256 MiB");
  const std::string extension = lowerExtension(path);
  MeshData mesh;
  std::string problem;
  if (extension == ".obj") {
    problem = readObj(path, mesh);
  } else if (extension == ".gltf" || extension == ".glb") {
    problem = readGltf(path, extension == ".glb", mesh);
  } else {
    return failed("expected a mesh file ending in .obj, .gltf or .glb");
  }
  if (problem.empty()) problem = checkMeshData(mesh);
  if (!problem.empty()) return failed(problem);
  load.mesh = std::move(mesh);
  return load;
}

}  // namespace drape_mesh
