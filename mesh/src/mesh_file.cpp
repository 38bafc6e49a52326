#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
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

namespace {

MeshLoad readMesh(std::string_view bytes, MeshFormat format, const std::string& folder, const std::string& name) {
  MeshData mesh;
  std::string problem =
      format == MeshFormat::Obj ? readObj(bytes, mesh) : readGltf(bytes, format == MeshFormat::Glb, folder, mesh);
  if (problem.empty()) problem = checkMeshData(mesh);
  MeshLoad load;
  if (problem.empty()) {
    load.mesh = std::move(mesh);
  } else {
    load.error = name + ": " + problem;
  }
  return load;
}

}  // namespace

MeshLoad loadMeshBytes(std::string_view bytes, MeshFormat format, const std::string& nameForMessages) {
  return readMesh(bytes, format, "", nameForMessages);
}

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
  const std::string extension = lowerExtension(path);
  MeshFormat format = MeshFormat::Obj;
  if (extension == ".gltf") {
    format = MeshFormat::Gltf;
  } else if (extension == ".glb") {
    format = MeshFormat::Glb;
  } else if (extension != ".obj") {
    return failed("expected a mesh file ending in .obj, .gltf or .glb");
  }
  if (bytes > kMostMeshBytes) return failed("the mesh file is larger than 256 MiB");
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(bytes), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(bytes))) return failed("cannot read the mesh file");
  // A glTF file's external buffers are found beside it.
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return readMesh(text, format, ((parent.empty() ? std::filesystem::path(".") : parent) / "").string(), path);
}

}  // namespace drape_mesh
