/// \file cloth_drawing.cpp
/// Grid UVs, and a mesh cloth's corner UVs matched to the world's triangles and welded per particle.

#include "cloth_drawing.h"

#include <algorithm>
#include <array>
#include <bit>
#include <unordered_map>

#include "drape/mesh_cloth_def.h"

namespace drape_render {
namespace {

ClothDrawing plain(const drape::ClothView& cloth) {
  return {{}, {}, {cloth.triangles.begin(), cloth.triangles.end()}, 0};
}

/// A grid's particle (i, j) at j * nu + i has UV (i / (nu - 1), j / (nv - 1)): no seams. A torn
/// grid's copies of a particle (after its nu * nv particles) have their original's UV.
ClothDrawing gridDrawing(const drape::ClothView& cloth, int checkerSquares) {
  ClothDrawing drawing = plain(cloth);
  drawing.checkerSquares = checkerSquares;
  const int nu = cloth.resolutionU, nv = cloth.resolutionV;
  drawing.uvs.reserve(cloth.x.size() * 2);
  for (std::size_t k = 0; k < cloth.x.size(); ++k) {
    const std::size_t grid = k < cloth.originalParticle.size() ? cloth.originalParticle[k] : k;
    drawing.uvs.push_back(float(grid % std::size_t(nu)) / float(nu - 1));
    drawing.uvs.push_back(float(grid / std::size_t(nu)) / float(nv - 1));
  }
  return drawing;
}

/// A drawn vertex: a particle and the exact bits of one UV it has.
struct Corner {
  std::uint32_t particle;
  std::uint32_t u, v;
  friend bool operator==(const Corner&, const Corner&) = default;
};

struct CornerHash {
  std::size_t operator()(const Corner& c) const {
    std::uint64_t h = c.particle * 0x9E3779B97F4A7C15ull;
    h ^= (std::uint64_t(c.u) << 32 | c.v) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};

/// A triangle by its three particles, in ascending order: the same whatever corner comes first.
struct TriangleKey {
  std::array<std::uint32_t, 3> particles;
  friend bool operator==(const TriangleKey&, const TriangleKey&) = default;
};

struct TriangleKeyHash {
  std::size_t operator()(const TriangleKey& key) const {
    std::uint64_t h = 0;
    for (const std::uint32_t p : key.particles) h = (h ^ p) * 0x100000001B3ull + 0x9E3779B97F4A7C15ull;
    return std::size_t(h ^ (h >> 29));
  }
};

TriangleKey keyOf(std::array<std::uint32_t, 3> particles) {
  std::sort(particles.begin(), particles.end());
  return {particles};
}

/// The world keeps the definition's triangles that it does not drop, mapped to particles, but in an
/// order of its own (grouped for the broad phase): each is found by its particles among the
/// definition's, and takes the UVs of that triangle's corners.
ClothDrawing meshDrawing(const drape::ClothView& cloth, const ClothSurface& surface) {
  const std::vector<std::uint32_t>& defTriangles = surface.triangles;
  if (defTriangles.empty() || surface.cornerUvs.size() != defTriangles.size() * 2) return plain(cloth);
  std::unordered_map<TriangleKey, std::size_t, TriangleKeyHash> byParticles;  // -> first corner in defTriangles
  for (std::size_t t = 0; t + 2 < defTriangles.size(); t += 3) {
    std::array<std::uint32_t, 3> particles{};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t vertex = defTriangles[t + k];
      particles[k] = vertex < cloth.vertexParticle.size() ? cloth.vertexParticle[vertex] : drape::kNoParticle;
    }
    byParticles.emplace(keyOf(particles), t);  // a repeated triangle keeps its first UVs
  }
  ClothDrawing drawing;
  drawing.checkerSquares = surface.checkerSquares;
  drawing.triangles.reserve(cloth.triangles.size());
  std::unordered_map<Corner, std::uint32_t, CornerHash> drawn;
  // A torn cloth's copy of a particle is found as the particle it was split from.
  auto originalOf = [&](std::uint32_t p) { return p < cloth.originalParticle.size() ? cloth.originalParticle[p] : p; };
  for (std::size_t t = 0; t + 2 < cloth.triangles.size(); t += 3) {
    const std::array<std::uint32_t, 3> particles{cloth.triangles[t], cloth.triangles[t + 1], cloth.triangles[t + 2]};
    const auto found =
        byParticles.find(keyOf({originalOf(particles[0]), originalOf(particles[1]), originalOf(particles[2])}));
    if (found == byParticles.end()) return plain(cloth);  // not this cloth's mesh
    for (const std::uint32_t particle : particles) {
      std::size_t corner = found->second;
      while (cloth.vertexParticle[defTriangles[corner]] != originalOf(particle)) ++corner;  // one of the three has it
      const float* uv = &surface.cornerUvs[corner * 2];
      const Corner key{particle, std::bit_cast<std::uint32_t>(uv[0]), std::bit_cast<std::uint32_t>(uv[1])};
      const auto [vertex, added] = drawn.emplace(key, std::uint32_t(drawing.vertexParticle.size()));
      if (added) {
        drawing.vertexParticle.push_back(particle);
        drawing.uvs.insert(drawing.uvs.end(), {uv[0], uv[1]});
      }
      drawing.triangles.push_back(vertex->second);
    }
  }
  return drawing;
}

}  // namespace

ClothDrawing clothDrawing(const drape::ClothView& cloth, const ClothSurface* surface) {
  if (surface == nullptr || surface->checkerSquares <= 0) return plain(cloth);
  if (cloth.resolutionU > 0) return gridDrawing(cloth, surface->checkerSquares);
  return meshDrawing(cloth, *surface);
}

}  // namespace drape_render
