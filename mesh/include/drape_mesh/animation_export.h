#pragma once
/// \file animation_export.h
/// Cloth animation written for other tools: an OBJ file per frame (Blender, any viewer), and a PC2
/// point cache (Blender's Mesh Cache modifier, 3ds Max) with its rest mesh as OBJ. The writers take
/// surfaces and frames and return the files' bytes; the caller writes them (atomically).

#include <cstdint>
#include <string>
#include <vector>

namespace drape_mesh {

/// One cloth's surface: its vertices in the order of its definition (a mesh file's own order), the
/// triangles over them and, optionally, two UVs per triangle corner.
struct Surface {
  std::string name;                      ///< the cloth's name (an OBJ object name)
  std::uint32_t vertexCount = 0;         ///< vertices
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle
  std::vector<float> cornerUvs;          ///< empty, or 6 per triangle
};

/// The positions of every surface at one moment: surface s's vertex v at positions[s][3 v .. 3 v + 2].
using Frame = std::vector<std::vector<float>>;

/// One frame as an OBJ file: an object per surface, `v` (exact to the float: 9 significant digits),
/// `vt` per corner where the surface has UVs, `vn` (area-weighted vertex normals), and faces.
std::string objText(const std::vector<Surface>& surfaces, const Frame& frame, const std::string& comment);

/// A PC2 point cache of the frames (every surface's vertices one after another, in order):
/// "POINTCACHE2\0", version 1, point count, start frame, sample rate (frames between samples: 1),
/// sample count, then the samples' points as little-endian floats.
std::string pc2Bytes(const std::vector<Frame>& frames, float startFrame);

/// The points of a PC2 cache, or an error: what a reader of the format sees (for tests and checks).
struct PointCache {
  std::uint32_t points = 0;
  float startFrame = 0.0f;
  float sampleRate = 0.0f;
  std::vector<std::vector<float>> samples;  ///< 3 floats per point each
  std::string error;                        ///< empty when read
};
PointCache readPc2(const std::string& bytes);

}  // namespace drape_mesh
