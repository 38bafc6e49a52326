// The cloths of drape_peers (peer_cloth.h): the curtain, and mesh cloths read from OBJ files.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "peers/peer_cloth.h"

#if defined(DRAPE_PEER_MESHES)
#include "drape_mesh/mesh_file.h"
#endif

namespace peers {

namespace {

float distance(drape::Vec3 p, drape::Vec3 q) {
  const float dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

float distanceSquared(drape::Vec3 p, drape::Vec3 q) {
  const float dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
  return dx * dx + dy * dy + dz * dz;
}

Link makeLink(const std::vector<drape::Vec3>& positions, std::uint32_t a, std::uint32_t b) {
  return {std::min(a, b), std::max(a, b), distance(positions[a], positions[b])};
}

// Whether a-b is the longest side of the triangle with corner c, by the same margin as drape's mesh
// builder (a right triangle's hypotenuse is; an equilateral triangle has no longest side), so that
// the shear links here are the ones drape makes.
bool isLongestSide(drape::Vec3 a, drape::Vec3 b, drape::Vec3 c) {
  const float shared = distanceSquared(a, b);
  return shared > 1.001f * distanceSquared(c, a) && shared > 1.001f * distanceSquared(c, b);
}

// Structural links (one per edge) and shear links (across an edge that is the longest side of both
// its triangles, between the opposite vertices) of a triangle mesh, each family sorted by vertex.
void meshLinks(PeerCloth& cloth) {
  struct Side {
    std::uint32_t first, second, opposite;
  };
  std::vector<Side> sides;
  const std::vector<std::uint32_t>& t = cloth.triangles;
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) {
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t a = t[k + static_cast<std::size_t>(corner)],
                          b = t[k + static_cast<std::size_t>((corner + 1) % 3)],
                          c = t[k + static_cast<std::size_t>((corner + 2) % 3)];
      sides.push_back({std::min(a, b), std::max(a, b), c});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return std::tie(x.first, x.second, x.opposite) < std::tie(y.first, y.second, y.opposite);
  });
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges, across;
  for (std::size_t begin = 0; begin < sides.size();) {
    std::size_t end = begin + 1;
    while (end < sides.size() && sides[end].first == sides[begin].first && sides[end].second == sides[begin].second)
      ++end;
    const std::uint32_t a = sides[begin].first, b = sides[begin].second;
    edges.emplace_back(a, b);
    for (std::size_t i = begin; i < end; ++i) {
      for (std::size_t j = i + 1; j < end; ++j) {
        const std::uint32_t c = sides[i].opposite, d = sides[j].opposite;
        const std::vector<drape::Vec3>& p = cloth.positions;
        if (c != d && isLongestSide(p[a], p[b], p[c]) && isLongestSide(p[a], p[b], p[d]))
          across.emplace_back(std::min(c, d), std::max(c, d));
      }
    }
    begin = end;
  }
  std::sort(across.begin(), across.end());
  across.erase(std::unique(across.begin(), across.end()), across.end());
  for (const auto& [a, b] : edges) cloth.structural.push_back(makeLink(cloth.positions, a, b));
  for (const auto& [c, d] : across) {
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(c, d)))
      cloth.shear.push_back(makeLink(cloth.positions, c, d));
  }
}

// A third of every triangle's area to each of its corners, scaled to kMass in all.
std::vector<float> massesByArea(const std::vector<drape::Vec3>& positions, const std::vector<std::uint32_t>& t) {
  std::vector<double> area(positions.size(), 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) {
    const drape::Vec3 a = positions[t[k]], b = positions[t[k + 1]], c = positions[t[k + 2]];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    const double third = std::sqrt(cx * cx + cy * cy + cz * cz) / 6.0;
    for (int corner = 0; corner < 3; ++corner) area[t[k + static_cast<std::size_t>(corner)]] += third;
    total += 3.0 * third;
  }
  std::vector<float> masses(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) masses[v] = static_cast<float>(kMass * area[v] / total);
  return masses;
}

}  // namespace

std::vector<Link> PeerCloth::links() const {
  std::vector<Link> all = structural;
  all.insert(all.end(), shear.begin(), shear.end());
  return all;
}

std::vector<bool> PeerCloth::pinMask() const {
  std::vector<bool> mask(positions.size(), false);
  for (const std::uint32_t v : pinned) mask[v] = true;
  return mask;
}

void PeerCloth::tethers(std::vector<std::uint32_t>& anchors, std::vector<float>& lengths) const {
  // Groups: pins joined by links, each named by its smallest pin.
  std::vector<std::uint32_t> root(positions.size());
  for (std::uint32_t v = 0; v < root.size(); ++v) root[v] = v;
  auto find = [&](std::uint32_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  const std::vector<bool> mask = pinMask();
  for (const Link& link : links()) {
    if (!mask[link.a] || !mask[link.b]) continue;
    const std::uint32_t a = find(link.a), b = find(link.b);
    root[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<int> groupOf(positions.size(), -1);
  std::vector<std::uint32_t> sorted = pinned;
  std::sort(sorted.begin(), sorted.end());
  for (const std::uint32_t v : sorted) {
    const std::uint32_t r = find(v);
    if (groupOf[r] < 0) {
      groupOf[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(groupOf[r])].push_back(v);
  }
  const std::size_t count = positions.size();
  anchors.assign(groups.size() * count, 0);
  lengths.assign(groups.size() * count, 0.0f);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::uint32_t v = 0; v < count; ++v) {
      std::uint32_t nearest = v;
      float best = 0.0f;
      if (!mask[v]) {
        best = std::numeric_limits<float>::infinity();
        for (const std::uint32_t pin : groups[g]) {
          const float d = length(positions[pin] - positions[v]);
          if (d < best) best = d, nearest = pin;
        }
      }
      anchors[g * count + v] = nearest;
      lengths[g * count + v] = best;
    }
  }
}

PeerCloth curtainCloth(int n) {
  // As curtain.h: particle (i, j) = j N + i at (-1 + 2 i / (N-1), 2 - 2 j / (N-1), 0).
  PeerCloth cloth;
  cloth.name = "curtain/n:" + std::to_string(n);
  cloth.gridN = n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double u = 2.0 * i / (n - 1), v = 2.0 * j / (n - 1);
      cloth.positions.push_back({static_cast<float>(-1.0 + u), static_cast<float>(2.0 - v), 0.0f});
    }
  }
  auto index = [n](int i, int j) { return static_cast<std::uint32_t>(j * n + i); };
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::uint32_t corners[2][6] = {
          {index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j), index(i + 1, j + 1), index(i, j + 1)},
          {index(i, j), index(i + 1, j), index(i, j + 1), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)}};
      for (const std::uint32_t c : corners[(i + j) % 2]) cloth.triangles.push_back(c);
    }
  }
  cloth.pinned = {index(0, 0), index(n - 1, 0)};
  cloth.masses.assign(cloth.positions.size(), kMass / static_cast<float>(n * n));  // drape shares equally
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) cloth.structural.push_back(makeLink(cloth.positions, index(i, j), index(i + 1, j)));
      if (j + 1 < n) cloth.structural.push_back(makeLink(cloth.positions, index(i, j), index(i, j + 1)));
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      cloth.shear.push_back(makeLink(cloth.positions, index(i, j), index(i + 1, j + 1)));
      cloth.shear.push_back(makeLink(cloth.positions, index(i + 1, j), index(i, j + 1)));
    }
  }
  return cloth;
}

std::optional<PeerCloth> meshCloth(const std::string& name, const std::string& path, const std::string& pins) {
#if defined(DRAPE_PEER_MESHES)
  const drape_mesh::MeshLoad load = drape_mesh::loadMeshFile(path);
  if (!load.ok()) {
    std::fprintf(stderr, "drape_peers: %s\n", load.error.c_str());
    return std::nullopt;
  }
  PeerCloth cloth;
  cloth.name = name;
  cloth.positions = load.mesh->positions;
  cloth.triangles = load.mesh->triangles;
  const std::vector<drape::Vec3>& p = cloth.positions;
  if (pins == "rim") {
    float centreX = 0.0f, centreZ = 0.0f, farthest = 0.0f;
    for (const drape::Vec3& q : p)
      centreX += q.x / static_cast<float>(p.size()), centreZ += q.z / static_cast<float>(p.size());
    auto radial = [&](drape::Vec3 q) { return std::hypot(q.x - centreX, q.z - centreZ); };
    for (const drape::Vec3& q : p) farthest = std::max(farthest, radial(q));
    for (std::uint32_t v = 0; v < p.size(); ++v)
      if (radial(p[v]) >= farthest - 1e-4f) cloth.pinned.push_back(v);
  } else {
    float top = p[0].y;
    for (const drape::Vec3& q : p) top = std::max(top, q.y);
    std::uint32_t left = 0, right = 0;
    bool found = false;
    for (std::uint32_t v = 0; v < p.size(); ++v) {
      if (p[v].y < top - 1e-6f) continue;
      if (!found || p[v].x < p[left].x) left = v;
      if (!found || p[v].x > p[right].x) right = v;
      found = true;
    }
    cloth.pinned = {left, right};
  }
  cloth.masses = massesByArea(cloth.positions, cloth.triangles);
  meshLinks(cloth);
  return cloth;
#else
  (void)pins;
  std::fprintf(stderr, "drape_peers: %s (%s): built without drape_mesh or the bench meshes\n", name.c_str(),
               path.c_str());
  return std::nullopt;
#endif
}

float worstStretch(const PeerCloth& cloth, const std::vector<drape::Vec3>& positions) {
  float worst = 0.0f;
  for (const Link& link : cloth.structural) {
    const float stretch = std::fabs(distance(positions[link.a], positions[link.b]) - link.rest) / link.rest;
    if (!std::isfinite(stretch)) return std::numeric_limits<float>::infinity();  // a cloth that blew up
    worst = std::max(worst, stretch);
  }
  return worst;
}

float fractionStretchedOver(const PeerCloth& cloth, const std::vector<drape::Vec3>& positions, float limit) {
  std::size_t over = 0;
  for (const Link& link : cloth.structural) {
    const float stretch = std::fabs(distance(positions[link.a], positions[link.b]) - link.rest) / link.rest;
    if (!(stretch <= limit)) ++over;  // non-finite counts as over
  }
  return cloth.structural.empty() ? 0.0f : static_cast<float>(over) / static_cast<float>(cloth.structural.size());
}

}  // namespace peers
