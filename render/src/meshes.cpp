/// \file meshes.cpp
/// Sphere, cylinder and box meshes.

#include "meshes.h"

#include <cmath>
#include <numbers>

namespace drape_render {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

void addVertex(MeshData& mesh, float px, float py, float pz, float nx, float ny, float nz) {
  mesh.vertices.insert(mesh.vertices.end(), {px, py, pz, nx, ny, nz});
}

std::uint32_t vertexCount(const MeshData& mesh) { return static_cast<std::uint32_t>(mesh.vertices.size() / 6); }

void addQuad(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

/// A disc at height y facing up (normalY = 1) or down (-1).
void addCap(MeshData& mesh, int segments, float y, float normalY) {
  const std::uint32_t centre = vertexCount(mesh);
  addVertex(mesh, 0.0f, y, 0.0f, 0.0f, normalY, 0.0f);
  for (int s = 0; s <= segments; ++s) {
    const float angle = kTwoPi * float(s) / float(segments);
    addVertex(mesh, std::cos(angle), y, std::sin(angle), 0.0f, normalY, 0.0f);
  }
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t a = centre + 1 + s, b = a + 1;
    if (normalY > 0.0f)
      mesh.indices.insert(mesh.indices.end(), {centre, b, a});
    else
      mesh.indices.insert(mesh.indices.end(), {centre, a, b});
  }
}

}  // namespace

MeshData sphereMesh(int slices, int stacks) {
  MeshData mesh;
  for (int j = 0; j <= stacks; ++j) {
    const float polar = std::numbers::pi_v<float> * float(j) / float(stacks);
    for (int i = 0; i <= slices; ++i) {
      const float azimuth = kTwoPi * float(i) / float(slices);
      const float x = std::sin(polar) * std::cos(azimuth), y = std::cos(polar), z = std::sin(polar) * std::sin(azimuth);
      addVertex(mesh, x, y, z, x, y, z);
    }
  }
  const std::uint32_t row = static_cast<std::uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = j * row + i;
      addQuad(mesh, a, a + 1, a + 1 + row, a + row);
    }
  }
  return mesh;
}

MeshData cylinderMesh(int segments) {
  MeshData mesh;
  for (int s = 0; s <= segments; ++s) {
    const float angle = kTwoPi * float(s) / float(segments);
    const float x = std::cos(angle), z = std::sin(angle);
    addVertex(mesh, x, 0.0f, z, x, 0.0f, z);
    addVertex(mesh, x, 1.0f, z, x, 0.0f, z);
  }
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t a = 2 * s;
    addQuad(mesh, a, a + 1, a + 3, a + 2);
  }
  addCap(mesh, segments, 1.0f, 1.0f);
  addCap(mesh, segments, 0.0f, -1.0f);
  return mesh;
}

MeshData boxMesh() {
  MeshData mesh;
  // Each face: its normal axis, and two in-face axes chosen so that u x v = normal (counter-clockwise).
  const float faces[6][9] = {
      {1, 0, 0, 0, 1, 0, 0, 0, 1},  {-1, 0, 0, 0, 0, 1, 0, 1, 0}, {0, 1, 0, 0, 0, 1, 1, 0, 0},
      {0, -1, 0, 1, 0, 0, 0, 0, 1}, {0, 0, 1, 1, 0, 0, 0, 1, 0},  {0, 0, -1, 0, 1, 0, 1, 0, 0},
  };
  for (const auto& f : faces) {
    const std::uint32_t first = vertexCount(mesh);
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      addVertex(mesh, 0.5f * (f[0] + c[0] * f[3] + c[1] * f[6]), 0.5f * (f[1] + c[0] * f[4] + c[1] * f[7]),
                0.5f * (f[2] + c[0] * f[5] + c[1] * f[8]), f[0], f[1], f[2]);
    }
    addQuad(mesh, first, first + 1, first + 2, first + 3);
  }
  return mesh;
}

}  // namespace drape_render
