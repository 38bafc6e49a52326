#pragma once
// Triangle meshes made in code, shared by the mesh tests and benchmarks: a grid triangulated as the
// library triangulates its own, a disc of concentric rings with irregular valences, a bent strip,
// and the same mesh with its vertices shuffled or split into a triangle soup.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "drape/drape.h"

namespace mesh_shapes {

// An n x n grid of `size` metres in the plane z = 0, vertex (i, j) = j * n + i at
// (-size/2 + size i/(n-1), top - size j/(n-1), 0); two triangles per cell with the diagonal
// alternating like a checkerboard (as buildGridTopology). Pinned at its two top corners.
inline drape::MeshClothDef gridMesh(int n, float size, float top) {
  drape::MeshClothDef def;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double u = size * static_cast<double>(i) / (n - 1), v = size * static_cast<double>(j) / (n - 1);
      def.positions.push_back({static_cast<float>(-0.5 * size + u), static_cast<float>(top - v), 0.0f});
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const auto p00 = static_cast<std::uint32_t>(j * n + i), p10 = p00 + 1, p01 = p00 + static_cast<std::uint32_t>(n),
                 p11 = p01 + 1;
      const std::uint32_t corners[2][6] = {{p00, p10, p11, p00, p11, p01}, {p00, p10, p01, p10, p11, p01}};
      for (std::uint32_t c : corners[(i + j) % 2]) def.triangles.push_back(c);
    }
  }
  def.pinned = {0u, static_cast<std::uint32_t>(n - 1)};
  return def;
}

// A horizontal disc of `rings` rings around a centre vertex at height y: ring r has 6 r vertices at
// radius r/rings (a little jittered, deterministically), each ring turned against the last, and the
// space between two rings triangulated by walking both by angle (a Delaunay-like triangulation
// whose valences vary from 4 to 8). 1 + 3 rings (rings + 1) vertices.
inline drape::MeshClothDef discMesh(int rings, float radius, float y) {
  drape::MeshClothDef def;
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  constexpr double kTau = 6.283185307179586;
  def.positions.push_back({0.0f, y, 0.0f});
  std::vector<std::uint32_t> ringStart{0, 1};
  std::vector<std::vector<double>> angles{{0.0}};
  for (int r = 1; r <= rings; ++r) {
    const int count = 6 * r;
    std::vector<double> ring;
    for (int k = 0; k < count; ++k) {
      const double step = kTau / count;
      const double angle = (k + 0.5 * (r % 2) + (r < rings ? jitter(random) : 0.0)) * step;
      const double distance = radius * (r + (r < rings ? jitter(random) : 0.0)) / rings;
      ring.push_back(angle);
      def.positions.push_back(
          {static_cast<float>(distance * std::cos(angle)), y, static_cast<float>(distance * std::sin(angle))});
    }
    angles.push_back(ring);
    ringStart.push_back(ringStart.back() + static_cast<std::uint32_t>(count));
  }
  // Ring 0 (the centre) to ring 1: a fan. Then each band by the angle walk.
  for (std::uint32_t k = 0; k < 6; ++k) def.triangles.insert(def.triangles.end(), {0u, 1 + (k + 1) % 6, 1 + k});
  for (int r = 1; r < rings; ++r) {
    const std::vector<double>& inner = angles[r];
    const std::vector<double>& outer = angles[r + 1];
    const std::size_t ni = inner.size(), no = outer.size();
    std::size_t i = 0, o = 0;
    auto angleOf = [](const std::vector<double>& ring, std::size_t k) {
      return ring[k % ring.size()] + kTau * static_cast<double>(k / ring.size());
    };
    while (i < ni || o < no) {
      const std::uint32_t a = ringStart[r] + static_cast<std::uint32_t>(i % ni);
      const std::uint32_t b = ringStart[r + 1] + static_cast<std::uint32_t>(o % no);
      const bool advanceOuter = o < no && (i >= ni || angleOf(outer, o + 1) < angleOf(inner, i + 1));
      if (advanceOuter) {
        def.triangles.insert(def.triangles.end(), {a, ringStart[r + 1] + static_cast<std::uint32_t>((o + 1) % no), b});
        ++o;
      } else {
        def.triangles.insert(def.triangles.end(), {a, ringStart[r] + static_cast<std::uint32_t>((i + 1) % ni), b});
        ++i;
      }
    }
  }
  return def;
}

// The vertices of the disc's outer ring.
inline std::vector<std::uint32_t> discRim(int rings) {
  std::vector<std::uint32_t> rim;
  const auto first = static_cast<std::uint32_t>(1 + 3 * (rings - 1) * rings);
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(6 * rings); ++k) rim.push_back(first + k);
  return rim;
}

// A strip `length` metres long and `width` wide, bent into a quarter of a cylinder of radius
// `radius` (axis along z, through (0, 0)): along the strip, n vertices on the arc; across, m.
inline drape::MeshClothDef bentStrip(int n, int m, float radius, float width) {
  drape::MeshClothDef def;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      const double angle = 1.5707963267948966 * i / (n - 1);
      def.positions.push_back({static_cast<float>(radius * std::cos(angle)),
                               static_cast<float>(radius * std::sin(angle)),
                               static_cast<float>(width * static_cast<double>(j) / (m - 1))});
    }
  }
  for (int j = 0; j + 1 < m; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const auto p00 = static_cast<std::uint32_t>(j * n + i), p10 = p00 + 1, p01 = p00 + static_cast<std::uint32_t>(n),
                 p11 = p01 + 1;
      def.triangles.insert(def.triangles.end(), {p00, p10, p11, p00, p11, p01});
    }
  }
  return def;
}

// The same mesh with its vertices in a random order (triangles and pins renumbered).
inline drape::MeshClothDef shuffled(const drape::MeshClothDef& def, unsigned seed) {
  std::vector<std::uint32_t> order(def.positions.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(seed));
  std::vector<std::uint32_t> newIndex(order.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) newIndex[order[k]] = k;
  drape::MeshClothDef result = def;
  for (std::uint32_t k = 0; k < order.size(); ++k) result.positions[k] = def.positions[order[k]];
  if (!def.vertexMasses.empty())
    for (std::uint32_t k = 0; k < order.size(); ++k) result.vertexMasses[k] = def.vertexMasses[order[k]];
  for (std::uint32_t& v : result.triangles) v = newIndex[v];
  for (std::uint32_t& v : result.pinned) v = newIndex[v];
  return result;
}

// The same mesh as a triangle soup: three vertices of its own for every triangle (what a file with
// no shared vertices, or with UV seams everywhere, gives). Pins are on every copy of a pinned vertex.
inline drape::MeshClothDef soup(const drape::MeshClothDef& def) {
  drape::MeshClothDef result = def;
  result.positions.clear();
  result.triangles.clear();
  result.pinned.clear();
  std::vector<std::uint8_t> pinned(def.positions.size(), 0);
  for (std::uint32_t v : def.pinned) pinned[v] = 1;
  for (std::uint32_t v : def.triangles) {
    const auto copy = static_cast<std::uint32_t>(result.positions.size());
    result.positions.push_back(def.positions[v]);
    result.triangles.push_back(copy);
    if (pinned[v]) result.pinned.push_back(copy);
  }
  return result;
}

}  // namespace mesh_shapes
