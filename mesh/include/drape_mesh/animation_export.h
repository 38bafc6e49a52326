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

namespace drape_mesh {

/// A sphere's path through the frames of an export.
struct SphereTrack {
  float radius = 0.0f;
  std::vector<float> positions;       ///< 3 per frame
  std::vector<std::uint8_t> present;  ///< 1 per frame: live (shown) or not yet fired / culled (hidden)
};

/// What a glTF export shows.
struct AnimationScene {
  std::vector<Surface> surfaces;     ///< the cloths
  std::vector<Frame> frames;         ///< at least one
  std::vector<float> times;          ///< seconds of each frame
  std::vector<SphereTrack> spheres;  ///< the projectiles and placed spheres
  bool hasGround = false;
  float groundHeight = 0.0f;
  bool stepped = false;  ///< frames held until the next (STEP) instead of blended (LINEAR)
};

/// A binary glTF 2.0 file (.glb): each cloth a mesh whose morph target k is frame k + 1 (as
/// displacements from frame 0), animated by weights that pick frame after frame; each sphere a node
/// of one shared unit sphere, moved (translation, linear) and shown or hidden (scale, stepped); the
/// ground a 100 m square. UVs are left out: glTF has one per vertex, and a seam has two.
std::string glbBytes(const AnimationScene& scene);

}  // namespace drape_mesh
