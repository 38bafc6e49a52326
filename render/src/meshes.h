#pragma once
/// \file meshes.h
/// Static meshes built in code: a unit sphere, a unit cylinder and a unit box, with normals. The
/// cannon is drawn from these with model matrices (renderer.cpp), so no model file is needed.

#include <cstdint>
#include <vector>

namespace drape_render {

/// Interleaved vertices (position xyz, normal xyz) and triangle indices.
struct MeshData {
  std::vector<float> vertices;         ///< 6 floats per vertex
  std::vector<std::uint32_t> indices;  ///< 3 per triangle, counter-clockwise from outside
};

/// Sphere of radius 1 about the origin, `slices` around y and `stacks` from pole to pole.
MeshData sphereMesh(int slices, int stacks);
/// Cylinder of radius 1 along +y from y = 0 to y = 1, capped, `segments` around.
MeshData cylinderMesh(int segments);
/// Box from -0.5 to 0.5 on every axis, flat-shaded faces.
MeshData boxMesh();

}  // namespace drape_render
