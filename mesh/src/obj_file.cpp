// Wavefront OBJ through Debian's tinyobjloader: `v` lines are the vertices, in order; every face
// is a polygon of them, fanned into triangles from its first corner; `vt` coordinates follow the
// corners. Materials, normals and groups are not needed for cloth and are ignored.

#include <tiny_obj_loader.h>

#include "mesh_reading.h"

namespace drape_mesh {

std::string readObj(std::string_view bytes, MeshData& mesh) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // fanned below, the same way for every polygon
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(std::string(bytes), "", config)) {
    std::string error = reader.Error();
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return error.empty() ? "not a readable OBJ file" : "not a readable OBJ file (" + error + ")";
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const std::size_t vertices = attrib.vertices.size() / 3;
  for (std::size_t v = 0; v < vertices; ++v)
    mesh.positions.push_back({attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]});
  const std::size_t uvCount = attrib.texcoords.size() / 2;
  bool everyCornerHasUv = uvCount > 0;
  std::vector<float> uvs;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t corner = 0;
    for (const unsigned char sides : shape.mesh.num_face_vertices) {
      if (sides < 3 || corner + sides > shape.mesh.indices.size()) return "a face has fewer than three corners";
      const tinyobj::index_t* face = &shape.mesh.indices[corner];
      for (unsigned k = 1; k + 1 < sides; ++k) {
        for (const tinyobj::index_t& index : {face[0], face[k], face[k + 1]}) {
          if (index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= vertices)
            return "a face names vertex " + std::to_string(index.vertex_index + 1) + ", but the file has " +
                   std::to_string(vertices) + " vertices";
          mesh.triangles.push_back(static_cast<std::uint32_t>(index.vertex_index));
          const bool hasUv = index.texcoord_index >= 0 && static_cast<std::size_t>(index.texcoord_index) < uvCount;
          everyCornerHasUv = everyCornerHasUv && hasUv;
          if (hasUv) {
            uvs.push_back(attrib.texcoords[2 * static_cast<std::size_t>(index.texcoord_index)]);
            uvs.push_back(attrib.texcoords[2 * static_cast<std::size_t>(index.texcoord_index) + 1]);
          }
        }
      }
      corner += sides;
    }
  }
  if (everyCornerHasUv) mesh.cornerUvs = std::move(uvs);
  return "";
}

}  // namespace drape_mesh
