#pragma once
/// \file peer_cloth.h
/// The cloths drape_peers gives every engine, engine-neutral: particles, triangles, pins, a mass per
/// particle and the distance links, all computed once here so that every engine gets the same ones.
///
/// - the curtain of bench/curtain.h (N x N, 2 m, pinned at its two top corners, structural links and
///   both diagonals of every cell), which drape builds as its own grid (ClothDef);
/// - a mesh from an OBJ file of scripts/make_meshes.py --bench, read with drape_mesh: the irregular
///   disc (its rim pinned) and the 256 x 256 grid (its two top corners pinned). The links are the
///   ones drape's MeshClothDef makes from triangles: one per edge (structural), and across every edge
///   shared by two triangles, where that edge is the longest of both, one between the two opposite
///   vertices (shear); drape's bend family is not used. Masses are spread by area (a third of every
///   triangle's area to each corner), as drape spreads a mesh cloth's mass, and given to drape too.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drape/math.h"

namespace peers {

/// Relaxation iterations per step (every engine's own kind: see the engines' notes).
inline constexpr int kIterations = 10;
/// Seconds per step.
inline constexpr float kTimestep = 1.0f / 60.0f;
/// Gravity along y, m/s^2.
inline constexpr float kGravity = -9.81f;
/// Total mass of every cloth, kilograms.
inline constexpr float kMass = 1.0f;

/// A distance link between two vertices.
struct Link {
  std::uint32_t a = 0, b = 0;  ///< vertex indices
  float rest = 0.0f;           ///< rest length, metres (the distance in the rest positions)
};

/// One cloth, as every engine is given it.
struct PeerCloth {
  std::string name;                      ///< "curtain/n:30", "disc_50k", "grid_256"
  int gridN = 0;                         ///< N for the curtain of curtain.h (drape builds its grid); 0 for a mesh
  std::vector<drape::Vec3> positions;    ///< rest positions, metres
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle
  std::vector<std::uint32_t> pinned;     ///< vertices that never move
  std::vector<float> masses;             ///< kilograms per vertex (pinned ones too: engines make them infinite)
  std::vector<Link> structural;          ///< one link per mesh edge (the grid's horizontal and vertical links)
  std::vector<Link> shear;               ///< the other diagonal of every quad
  /// All links, structural then shear.
  std::vector<Link> links() const;
  /// True for a pinned vertex.
  std::vector<bool> pinMask() const;
  /// Long-range attachments as drape makes them: each vertex tethered to the nearest pin of each
  /// group of pins joined by links (the curtain's two corners are two groups, the disc's rim one),
  /// layer after layer (tether l of vertex v is entry l * vertices + v), the length its straight
  /// distance at rest (these cloths are flat, so that is the distance along the surface). A pin is
  /// tethered to itself with length 0.
  void tethers(std::vector<std::uint32_t>& anchors, std::vector<float>& lengths) const;
};

/// The N x N curtain of bench/curtain.h.
PeerCloth curtainCloth(int n);
/// A mesh cloth from an OBJ file; pins: "rim" (the vertices farthest from the vertical axis through
/// the centre, within 1e-4 m) or "top-corners" (the highest vertices with the smallest and largest
/// x). Empty with a message on stderr if the file cannot be read.
std::optional<PeerCloth> meshCloth(const std::string& name, const std::string& path, const std::string& pins);

/// Largest relative stretch |l - r| / r of the cloth's structural links at the given positions;
/// infinite if a position is not finite.
float worstStretch(const PeerCloth& cloth, const std::vector<drape::Vec3>& positions);
/// Fraction of the structural links whose relative stretch exceeds limit (the worst link alone can
/// be one pulled corner; this says whether the cloth as a whole holds).
float fractionStretchedOver(const PeerCloth& cloth, const std::vector<drape::Vec3>& positions, float limit);

}  // namespace peers
