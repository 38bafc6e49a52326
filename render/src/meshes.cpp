/// \file meshes.cpp
/// Sphere, cylinder and box meshes.

#include "meshes.h"

#include <algorithm>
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

MeshData capsuleMesh(float radius, float halfHeight, int slices, int stacks) {
  MeshData mesh;
  const int half = std::max(stacks / 2, 1);
  // Rows from the top pole to the bottom one; the equator is two rows, one on each half sphere,
  // and the quads between them are the cylinder (whose normals are the equator's: no crease).
  for (int row = 0; row <= 2 * half + 1; ++row) {
    const bool upper = row <= half;
    const int j = upper ? row : row - 1;
    const float polar = std::numbers::pi_v<float> * float(j) / float(2 * half);
    const float offset = upper ? halfHeight : -halfHeight;
    for (int i = 0; i <= slices; ++i) {
      const float azimuth = kTwoPi * float(i) / float(slices);
      const float x = std::sin(polar) * std::cos(azimuth), y = std::cos(polar), z = std::sin(polar) * std::sin(azimuth);
      addVertex(mesh, radius * x, radius * y + offset, radius * z, x, y, z);
    }
  }
  const std::uint32_t row = static_cast<std::uint32_t>(slices + 1);
  for (int j = 0; j <= 2 * half; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = j * row + i;
      addQuad(mesh, a, a + 1, a + 1 + row, a + row);
    }
  }
  return mesh;
}

MeshData dividedBoxMesh(drape::Vec3 halfExtents, float cell) {
  MeshData mesh;
  const float h[3] = {halfExtents.x, halfExtents.y, halfExtents.z};
  const auto cellsAlong = [cell](float length) { return std::clamp(int(std::ceil(length / cell)), 1, 64); };
  // Each face: its normal axis n and sign, and two in-face axes u, v with u x v along the normal.
  for (int n = 0; n < 3; ++n) {
    for (const float sign : {1.0f, -1.0f}) {
      const int u = sign > 0.0f ? (n + 1) % 3 : (n + 2) % 3, v = sign > 0.0f ? (n + 2) % 3 : (n + 1) % 3;
      const int cu = cellsAlong(2.0f * h[u]), cv = cellsAlong(2.0f * h[v]);
      const std::uint32_t first = vertexCount(mesh);
      for (int b = 0; b <= cv; ++b) {
        for (int a = 0; a <= cu; ++a) {
          float p[3] = {}, normal[3] = {};
          p[n] = sign * h[n];
          p[u] = h[u] * (2.0f * float(a) / float(cu) - 1.0f);
          p[v] = h[v] * (2.0f * float(b) / float(cv) - 1.0f);
          normal[n] = sign;
          addVertex(mesh, p[0], p[1], p[2], normal[0], normal[1], normal[2]);
        }
      }
      const std::uint32_t stride = static_cast<std::uint32_t>(cu + 1);
      for (int b = 0; b < cv; ++b) {
        for (int a = 0; a < cu; ++a) {
          const std::uint32_t corner = first + b * stride + a;
          addQuad(mesh, corner, corner + 1, corner + 1 + stride, corner + stride);
        }
      }
    }
  }
  return mesh;
}

MeshData planeMesh(float halfSize, int cells) {
  MeshData mesh;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i)
      addVertex(mesh, halfSize * (2.0f * float(i) / float(cells) - 1.0f), 0.0f,
                halfSize * (2.0f * float(j) / float(cells) - 1.0f), 0.0f, 1.0f, 0.0f);
  }
  const std::uint32_t stride = static_cast<std::uint32_t>(cells + 1);
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const std::uint32_t corner = j * stride + i;
      addQuad(mesh, corner, corner + stride, corner + stride + 1, corner + 1);  // counter-clockwise from +y
    }
  }
  return mesh;
}

MeshData facetedMesh(std::span<const drape::Vec3> vertices, std::span<const std::uint32_t> triangles) {
  MeshData mesh;
  mesh.vertices.reserve(triangles.size() * 6);
  mesh.indices.reserve(triangles.size());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const drape::Vec3 a = vertices[triangles[t]], b = vertices[triangles[t + 1]], c = vertices[triangles[t + 2]];
    drape::Vec3 normal = drape::normalize(drape::cross(b - a, c - a));
    if (drape::lengthSquared(normal) == 0.0f) normal = {0.0f, 1.0f, 0.0f};
    for (const drape::Vec3& p : {a, b, c}) {
      mesh.indices.push_back(vertexCount(mesh));
      addVertex(mesh, p.x, p.y, p.z, normal.x, normal.y, normal.z);
    }
  }
  return mesh;
}

}  // namespace drape_render
