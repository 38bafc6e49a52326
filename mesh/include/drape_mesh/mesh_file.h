#pragma once
/// \file mesh_file.h
/// Triangle meshes from files, for cloth: Wavefront OBJ (Debian's tinyobjloader) and glTF 2.0, .gltf
/// or .glb (Debian's tinygltf). What is read is what a cloth needs: vertex positions, triangles,
/// the UVs of every triangle corner where the file has them, and a pin weight per vertex where a
/// glTF file has one. Every failure is one message "<file>: <what is wrong>"; nothing throws.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drape/math.h"

namespace drape_mesh {

/// A triangle mesh as the file holds it (vertices in the file's order).
struct MeshData {
  std::vector<drape::Vec3> positions;    ///< vertex positions, in the file's units (metres)
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle (polygons fanned)
  /// Two texture coordinates (u, v) per triangle corner, six per triangle; empty when the file has
  /// none. Per corner, not per vertex: a seam gives one vertex two UVs.
  std::vector<float> cornerUvs;
  /// One weight in [0, 1] per vertex from a glTF attribute: `_PIN` where the file has it, else the
  /// red channel of `COLOR_0`; empty otherwise (OBJ files carry none).
  std::vector<float> pinWeights;
};

/// A mesh, or why there is none.
struct MeshLoad {
  std::optional<MeshData> mesh;  ///< set on success
  std::string error;             ///< "<file>: <what is wrong>" on failure; empty on success
  bool ok() const { return mesh.has_value(); }
};

/// Largest mesh file read, bytes.
inline constexpr std::uintmax_t kMostMeshBytes = std::uintmax_t{256} << 20;

/// Reads a mesh file by its extension (.obj, .gltf, .glb; any case). A glTF file's default scene
/// (or its first) is read node by node with each node's transform applied; its triangle
/// primitives are joined into one mesh.
MeshLoad loadMeshFile(const std::string& path);

/// The formats loadMeshBytes reads.
enum class MeshFormat { Obj, Gltf, Glb };

/// Reads a mesh from bytes in memory, as loadMeshFile reads a file of that format; nameForMessages
/// starts the error message. A glTF document read this way may only hold its buffers inline (data
/// URIs or the GLB's own chunk): it has no folder to find others in, and no file is opened.
MeshLoad loadMeshBytes(std::string_view bytes, MeshFormat format, const std::string& nameForMessages);

}  // namespace drape_mesh
