#pragma once
/// \file meshes.h
/// Static meshes built in code: a unit sphere, a unit cylinder and a unit box, with normals. The
/// cannon is drawn from these with model matrices (renderer.cpp), so no model file is needed. The
/// colliders' meshes are built in their own frames from their shapes: capsules, finely divided boxes
/// and planes, and triangle soups.

#include <cstdint>
#include <span>
#include <vector>

#include "drape/math.h"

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

/// The points within radius of the segment from (0, -halfHeight, 0) to (0, halfHeight, 0): two
/// half spheres joined by a cylinder, smooth normals, `slices` around y and `stacks` (even) from
/// pole to pole. halfHeight 0 is a sphere.
MeshData capsuleMesh(float radius, float halfHeight, int slices, int stacks);
/// A box of these half extents about the origin, each face divided into squares of about `cell`
/// metres (1 to 64 along a side): the renderer shades per vertex, so a large face needs vertices
/// inside it to show a shadow falling on it.
MeshData dividedBoxMesh(drape::Vec3 halfExtents, float cell);
/// The square |x|, |z| <= halfSize of the plane y = 0, facing +y, in cells x cells squares.
MeshData planeMesh(float halfSize, int cells);
/// A triangle soup (three vertex indices per triangle) with flat faces: each triangle its own three
/// vertices and its face normal (a degenerate one gets +y).
MeshData facetedMesh(std::span<const drape::Vec3> vertices, std::span<const std::uint32_t> triangles);

}  // namespace drape_render
