#include "mesh_topology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "dihedral_bend.h"
#include "drape/assert.h"

namespace drape {
namespace {

// ---- Cleaning --------------------------------------------------------------------------------------

// Union-find whose representative is always the smallest member, so welding does not depend on the
// order in which close pairs are found.
struct SmallestRoot {
  std::vector<std::uint32_t> parent;
  explicit SmallestRoot(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent[b] = a;
    if (b < a) parent[a] = b;
  }
};

// Most vertex pairs the weld compares per vertex (and a million more): a hostile cluster of vertices
// in a few cells then costs bounded time, the pairs beyond it are not welded, and any triangle they
// leave without area is dropped. A mesh of real cloth compares a few pairs per vertex.
constexpr std::size_t kWeldPairsPerVertex = 32;

// Vertices within `distance` of each other, found cell by cell in a grid of that size: the vertices
// of each cell are compared with each other and with those of the 13 neighbouring cells after it
// (the 13 before it compare themselves with it).
std::vector<std::uint32_t> weldVertices(const std::vector<Vec3>& positions, float distance) {
  const std::size_t n = positions.size();
  SmallestRoot roots(n);
  float largest = 0.0f;
  for (const Vec3& p : positions) largest = std::max({largest, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  // Cells no finer than keeps their coordinates within 2^50; below that, only equal positions weld.
  const double cell = std::max({static_cast<double>(distance), largest * std::ldexp(1.0, -50), 1e-30});
  using Key = std::array<std::int64_t, 3>;
  auto keyOf = [&](const Vec3& p) -> Key {
    return {static_cast<std::int64_t>(std::floor(p.x / cell)), static_cast<std::int64_t>(std::floor(p.y / cell)),
            static_cast<std::int64_t>(std::floor(p.z / cell))};
  };
  std::vector<std::pair<Key, std::uint32_t>> sorted(n);
  for (std::uint32_t v = 0; v < n; ++v) sorted[v] = {keyOf(positions[v]), v};
  std::sort(sorted.begin(), sorted.end());
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      // In unsigned arithmetic, which wraps: a cell index reaches 2^50, and a signed product that
      // overflows is undefined (fuzz/mesh_file_fuzz found one).
      const auto mix = [](std::int64_t c, std::uint64_t prime) { return static_cast<std::uint64_t>(c) * prime; };
      return std::hash<std::uint64_t>()(mix(k[0], 73856093u) ^ mix(k[1], 19349663u) ^ mix(k[2], 83492791u));
    }
  };
  std::unordered_map<Key, std::pair<std::size_t, std::size_t>, KeyHash> cells;  // key -> range of sorted
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin;
    while (end < n && sorted[end].first == sorted[begin].first) ++end;
    cells.emplace(sorted[begin].first, std::make_pair(begin, end));
    begin = end;
  }
  const float distanceSq = distance * distance;
  std::size_t budget = kWeldPairsPerVertex * n + 1000000;
  auto compare = [&](std::uint32_t u, std::uint32_t v) {
    --budget;
    if (lengthSquared(positions[u] - positions[v]) <= distanceSq) roots.join(u, v);
  };
  for (std::size_t begin = 0; begin < n;) {
    const Key key = sorted[begin].first;
    const std::size_t end = cells[key].second;
    for (std::size_t i = begin; i < end && budget > 0; ++i)
      for (std::size_t j = i + 1; j < end && budget > 0; ++j) compare(sorted[i].second, sorted[j].second);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const Key other{key[0] + dx, key[1] + dy, key[2] + dz};
          if (!(key < other)) continue;
          const auto it = cells.find(other);
          if (it == cells.end()) continue;
          for (std::size_t i = begin; i < end && budget > 0; ++i)
            for (std::size_t j = it->second.first; j < it->second.second && budget > 0; ++j)
              compare(sorted[i].second, sorted[j].second);
        }
      }
    }
    begin = end;
  }
  std::vector<std::uint32_t> weldedTo(n);
  for (std::uint32_t v = 0; v < n; ++v) weldedTo[v] = roots.find(v);
  return weldedTo;
}

// Whether a triangle has no area to speak of: its height is below a millionth of its longest side.
bool isDegenerate(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, bc = c - b;
  const float longestSq = std::max({lengthSquared(ab), lengthSquared(ac), lengthSquared(bc)});
  const float twiceArea = length(cross(ab, ac));
  return !(twiceArea > 1e-6f * longestSq);
}

}  // namespace

const char* cleanMesh(const MeshClothDef& def, CleanedMesh& mesh) {
  mesh.weldedTo = weldVertices(def.positions, def.weldDistance);
  mesh.triangles.clear();
  // Triangles with three distinct corners and an area, then the first of each set of three corners.
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (std::size_t t = 0; t + 2 < def.triangles.size(); t += 3) {
    const std::uint32_t a = mesh.weldedTo[def.triangles[t]], b = mesh.weldedTo[def.triangles[t + 1]],
                        c = mesh.weldedTo[def.triangles[t + 2]];
    if (a == b || b == c || a == c) continue;
    if (isDegenerate(def.positions[a], def.positions[b], def.positions[c])) continue;
    kept.push_back({a, b, c});
  }
  std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> sorted(kept.size());
  for (std::uint32_t t = 0; t < kept.size(); ++t) {
    std::array<std::uint32_t, 3> corners = kept[t];
    std::sort(corners.begin(), corners.end());
    sorted[t] = {corners, t};
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint8_t> repeat(kept.size(), 0);
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    if (sorted[k].first == sorted[k - 1].first) repeat[sorted[k].second] = 1;
  }
  std::vector<std::uint8_t> used(def.positions.size(), 0);
  for (std::size_t t = 0; t < kept.size(); ++t) {
    if (repeat[t]) continue;
    for (std::uint32_t corner : kept[t]) {
      mesh.triangles.push_back(corner);
      used[corner] = 1;
    }
  }
  mesh.particles = static_cast<std::uint32_t>(std::count(used.begin(), used.end(), 1));
  if (mesh.triangles.empty()) return "triangles: none is left with an area once close vertices are welded";
  if (mesh.particles > kMaxClothParticles) return "positions: too many particles (at most kMaxClothParticles)";
  return "";
}

namespace {

// ---- Particle order and tiles -------------------------------------------------------------------------

float component(Vec3 v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// The median length of the triangles' edges: the mesh's typical spacing.
double medianEdge(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& triangles) {
  std::vector<double> lengths;
  lengths.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    for (int e = 0; e < 3; ++e)
      lengths.push_back(distanceOf(positions[triangles[t + e]], positions[triangles[t + (e + 1) % 3]]));
  }
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2];
}

// The scan order: particles in rows one spacing apart along the mesh's longest extent, each row
// along its second longest. Links join particles a few rows apart at most, so tiles of whole rows
// keep every link within two neighbouring tiles, and a regular grid comes out in its own row-major
// order (the kernels then find its strided runs). Returns, per vertex representative, its row.
struct ScanOrder {
  std::vector<std::uint32_t> particleOf;  // per vertex (representatives only): its particle, or kNoParticle
  std::vector<std::uint32_t> vertexOf;    // per particle: its representative vertex
  std::vector<std::int64_t> row;          // per particle
};

ScanOrder scanOrder(const MeshClothDef& def, const CleanedMesh& mesh, double spacing) {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint8_t> used(def.positions.size(), 0);
  for (std::uint32_t v : mesh.triangles) used[v] = 1;
  Aabb box{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (std::uint32_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    vertices.push_back(v);
    const Vec3 p = def.positions[v];
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
  }
  const Vec3 extent = box.max - box.min;
  std::array<int, 3> axes{0, 1, 2};
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return component(extent, a) > component(extent, b); });
  const int along = axes[0], across = axes[1];
  auto rowOf = [&](std::uint32_t v) {
    return static_cast<std::int64_t>(
        std::llround((double{component(def.positions[v], along)} - component(box.min, along)) / spacing));
  };
  std::sort(vertices.begin(), vertices.end(), [&](std::uint32_t a, std::uint32_t b) {
    const std::int64_t ra = rowOf(a), rb = rowOf(b);
    if (ra != rb) return ra < rb;
    const float ca = component(def.positions[a], across), cb = component(def.positions[b], across);
    if (ca != cb) return ca < cb;
    return a < b;
  });
  ScanOrder order;
  order.particleOf.assign(def.positions.size(), kNoParticle);
  order.vertexOf = vertices;
  for (std::uint32_t k = 0; k < vertices.size(); ++k) {
    order.particleOf[vertices[k]] = k;
    order.row.push_back(rowOf(vertices[k]));
  }
  return order;
}

// Tiles of whole rows, each at least `target` particles and at least `span` rows wide (the most rows
// a link spans), so that every link's second end is in its first end's tile or the next.
void buildTiles(const std::vector<std::int64_t>& row, std::int64_t span, std::uint32_t target,
                ClothTopology& topology) {
  const auto particles = static_cast<std::uint32_t>(row.size());
  topology.tileStart.assign(1, 0);
  std::uint32_t begin = 0;
  while (begin < particles) {
    std::uint32_t end = begin;
    while (end < particles && (end - begin < target || row[end] - row[begin] < span)) {
      const std::int64_t r = row[end];
      while (end < particles && row[end] == r) ++end;  // whole rows
    }
    topology.tileStart.push_back(end);
    begin = end;
  }
  // A last tile narrower than a link's span joins the one before it.
  const std::size_t tiles = topology.tileStart.size() - 1;
  if (tiles >= 2 && row[particles - 1] - row[topology.tileStart[tiles - 1]] < span) {
    topology.tileStart.erase(topology.tileStart.end() - 2);
  }
  topology.tileCount = static_cast<std::uint32_t>(topology.tileStart.size() - 1);
}

std::uint32_t tileOf(const ClothTopology& topology, std::uint32_t particle) {
  const auto it = std::upper_bound(topology.tileStart.begin(), topology.tileStart.end(), particle);
  return static_cast<std::uint32_t>(it - topology.tileStart.begin() - 1);
}

// ---- Links ----------------------------------------------------------------------------------------

struct Link {
  std::uint32_t first = 0, second = 0;  // first < second
  std::uint8_t kind = 0;
  friend bool operator<(const Link& a, const Link& b) {
    return std::tie(a.first, a.second, a.kind) < std::tie(b.first, b.second, b.kind);
  }
};

Link makeLink(std::uint32_t a, std::uint32_t b, ConstraintKind kind) {
  return {std::min(a, b), std::max(a, b), static_cast<std::uint8_t>(kind)};
}

// An edge of a triangle and the corner opposite it.
struct EdgeSide {
  std::uint32_t first = 0, second = 0, opposite = 0, triangle = 0;
};

// Every triangle's three edges, sorted by edge: the sides of one edge are consecutive.
std::vector<EdgeSide> edgeSides(const std::vector<std::uint32_t>& triangles) {
  std::vector<EdgeSide> sides;
  sides.reserve(triangles.size());
  for (std::uint32_t t = 0; t * 3 < triangles.size(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = triangles[3 * t + e], b = triangles[3 * t + (e + 1) % 3],
                          c = triangles[3 * t + (e + 2) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), c, t});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const EdgeSide& x, const EdgeSide& y) {
    return std::tie(x.first, x.second, x.triangle) < std::tie(y.first, y.second, y.triangle);
  });
  return sides;
}

bool sameEdge(const EdgeSide& x, const EdgeSide& y) { return x.first == y.first && x.second == y.second; }

// Whether the edge a-b is the longest side of the triangle with corner c, with a margin (a right
// triangle's hypotenuse is; an equilateral triangle has no longest side).
bool isLongestSide(Vec3 a, Vec3 b, Vec3 c) {
  const float shared = lengthSquared(b - a);
  return shared > 1.001f * lengthSquared(c - a) && shared > 1.001f * lengthSquared(c - b);
}

// The shortest way from c to d over the surface of the two triangles that share the edge a-b: the
// two unfolded into one plane, if the straight line between them there crosses the edge; infinite
// otherwise (the way is then through a or b, along edges).
double unfoldedDistance(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  const double ab = distanceOf(a, b);
  auto coordinates = [&](Vec3 p, double& along, double& off) {
    const double ap = distanceOf(a, p), bp = distanceOf(b, p);
    along = (ap * ap - bp * bp + ab * ab) / (2.0 * ab);
    off = std::sqrt(std::max(0.0, ap * ap - along * along));
  };
  double cu = 0.0, cv = 0.0, du = 0.0, dv = 0.0;
  coordinates(c, cu, cv);
  coordinates(d, du, dv);
  const double crossing = cv + dv > 0.0 ? cu + (du - cu) * cv / (cv + dv) : cu;
  if (crossing < 0.0 || crossing > ab) return std::numeric_limits<double>::infinity();
  return std::hypot(du - cu, cv + dv);
}

struct MeshLinks {
  std::vector<Link> links;  // structural, then shear, then bend; each family in (first, second) order
  // The mesh's edges and its triangle pairs' unfolded ways, whatever families are built: the graph
  // along which tethers are measured and pins grouped.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<std::tuple<std::uint32_t, std::uint32_t, double>> acrossPairs;
  // With dihedral bending, every pair of triangles on an edge: a, b (the edge), c, d (opposite).
  std::vector<std::array<std::uint32_t, 4>> hinges;
};

// diagonalsAreShear: an edge that is the longest side of all its triangles (a quad's diagonal) is a
// shear link rather than a structural one, as on a grid (a torn grid is rebuilt as a mesh, tearing.h).
MeshLinks buildLinks(const std::vector<Vec3>& rest, const std::vector<std::uint32_t>& triangles,
                     const MeshClothDef& def, bool diagonalsAreShear = false) {
  MeshLinks result;
  // Dihedral bending takes the place of the bend links (never both: each resists the same folding).
  const bool dihedral = def.bendModel == BendModel::Dihedral && def.bend.enabled;
  const std::vector<EdgeSide> sides = edgeSides(triangles);
  std::vector<Link> across;
  std::vector<std::uint8_t> isDiagonal;  // per entry of result.edges
  for (std::size_t begin = 0; begin < sides.size();) {
    std::size_t end = begin + 1;
    while (end < sides.size() && sameEdge(sides[end], sides[begin])) ++end;
    const std::uint32_t a = sides[begin].first, b = sides[begin].second;
    bool diagonal = diagonalsAreShear;
    for (std::size_t i = begin; i < end && diagonal; ++i)
      diagonal = isLongestSide(rest[a], rest[b], rest[sides[i].opposite]);
    result.edges.push_back({a, b});
    isDiagonal.push_back(static_cast<std::uint8_t>(diagonal));
    // Every pair of the edge's triangles: one pair on a manifold edge, more on a non-manifold one.
    for (std::size_t i = begin; i < end; ++i) {
      for (std::size_t j = i + 1; j < end; ++j) {
        const std::uint32_t c = sides[i].opposite, d = sides[j].opposite;
        if (c == d) continue;
        const bool quad = isLongestSide(rest[a], rest[b], rest[c]) && isLongestSide(rest[a], rest[b], rest[d]);
        across.push_back(makeLink(c, d, quad ? ConstraintKind::Shear : ConstraintKind::Bend));
        result.acrossPairs.emplace_back(c, d, unfoldedDistance(rest[a], rest[b], rest[c], rest[d]));
        if (dihedral) result.hinges.push_back({a, b, c, d});
      }
    }
    begin = end;
  }
  // A link across an edge that is also an edge, or repeats another, is left out (the first kept:
  // shear before bend).
  std::sort(across.begin(), across.end());
  std::vector<Link> families[kConstraintKindCount];
  for (std::size_t e = 0; e < result.edges.size(); ++e) {
    const auto [a, b] = result.edges[e];
    const ConstraintKind kind = isDiagonal[e] ? ConstraintKind::Shear : ConstraintKind::Structural;
    families[static_cast<int>(kind)].push_back(makeLink(a, b, kind));
  }
  for (std::size_t k = 0; k < across.size(); ++k) {
    const Link& link = across[k];
    if (k > 0 && across[k - 1].first == link.first && across[k - 1].second == link.second) continue;
    const bool isEdge =
        std::binary_search(result.edges.begin(), result.edges.end(), std::make_pair(link.first, link.second));
    if (!isEdge) families[link.kind].push_back(link);
  }
  const ConstraintParams* params[kConstraintKindCount] = {&def.structural, &def.shear, &def.bend};
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    const bool bendLinks = kind != static_cast<int>(ConstraintKind::Bend) || !dihedral;
    if (params[kind]->enabled && bendLinks)
      result.links.insert(result.links.end(), families[kind].begin(), families[kind].end());
  }
  return result;
}

// ---- Colouring -------------------------------------------------------------------------------------

// The colours already taken at each particle: 64 in a word, more (a particle with more than 63
// links of one family, the centre of a fan) in a side table.
class TakenColours {
 public:
  explicit TakenColours(std::size_t particles) : low_(particles, 0) {}
  bool taken(std::uint32_t particle, std::uint32_t colour) const {
    if (colour < 64) return (low_[particle] >> colour) & 1u;
    const auto it = high_.find(particle);
    return it != high_.end() && colour - 64 < it->second.size() && it->second[colour - 64];
  }
  void take(std::uint32_t particle, std::uint32_t colour) {
    if (colour < 64) {
      low_[particle] |= std::uint64_t{1} << colour;
      return;
    }
    std::vector<bool>& more = high_[particle];
    if (more.size() <= colour - 64) more.resize(colour - 63, false);
    more[colour - 64] = true;
  }

 private:
  std::vector<std::uint64_t> low_;
  std::unordered_map<std::uint32_t, std::vector<bool>> high_;
};

// Colours one family's links greedily (the smallest colour free at both ends). A direction that
// many links share (an index offset: on a regular part of the mesh, the links of one grid direction)
// is coloured first and on colours of its own, in the order of first ends, so that each of its
// batches holds long runs with both ends advancing by a fixed stride, which the kernels load
// without gathers (on a grid mesh: rows of consecutive links, as a grid's own batches). The other
// links then take the smallest colour free at both ends among all. Appends the batches, each in
// tile order, to the constraint list.
void colourFamily(std::vector<Link> links, std::size_t particles, ClothTopology& topology,
                  std::vector<std::uint32_t>& first, std::vector<std::uint32_t>& second, std::vector<float>& rest,
                  const std::vector<Vec3>& positions, ConstraintKind kind) {
  std::unordered_map<std::uint32_t, std::uint32_t> linksAtOffset;
  for (const Link& link : links) ++linksAtOffset[link.second - link.first];
  // A direction has colours of its own when it holds a tenth of the family (at most ten do).
  const std::size_t regular = std::max<std::size_t>(64, links.size() / 10);
  auto isRegular = [&](const Link& link) { return linksAtOffset[link.second - link.first] >= regular; };
  auto colourOrder = [&](const Link& a, const Link& b) {
    const bool ra = isRegular(a), rb = isRegular(b);
    return std::make_tuple(!ra, a.second - a.first, a.first) < std::make_tuple(!rb, b.second - b.first, b.first);
  };
  std::sort(links.begin(), links.end(), colourOrder);
  TakenColours taken(particles);
  std::vector<std::uint32_t> colourOf(links.size());
  std::uint32_t colours = 0, lowest = 0;  // a regular direction's colours start at `lowest`
  for (std::size_t k = 0; k < links.size(); ++k) {
    const bool startsDirection =
        k > 0 && isRegular(links[k]) && links[k].second - links[k].first != links[k - 1].second - links[k - 1].first;
    if (startsDirection) lowest = colours;
    if (!isRegular(links[k])) lowest = 0;
    std::uint32_t colour = lowest;
    while (taken.taken(links[k].first, colour) || taken.taken(links[k].second, colour)) ++colour;
    taken.take(links[k].first, colour);
    taken.take(links[k].second, colour);
    colourOf[k] = colour;
    colours = std::max(colours, colour + 1);
  }
  std::vector<std::vector<Link>> batches(colours);
  for (std::size_t k = 0; k < links.size(); ++k) batches[colourOf[k]].push_back(links[k]);
  for (std::vector<Link>& batch : batches) {
    std::vector<std::uint32_t> tiles(batch.size());
    std::vector<std::uint32_t> order(batch.size());
    std::iota(order.begin(), order.end(), 0u);
    for (std::size_t k = 0; k < batch.size(); ++k) tiles[k] = tileOf(topology, batch[k].first);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return std::make_tuple(tiles[a], batch[a].second - batch[a].first, batch[a].first) <
             std::make_tuple(tiles[b], batch[b].second - batch[b].first, batch[b].first);
    });
    const auto begin = static_cast<std::uint32_t>(first.size());
    for (std::uint32_t k : order) {
      first.push_back(batch[k].first);
      second.push_back(batch[k].second);
      rest.push_back(static_cast<float>(distanceOf(positions[batch[k].first], positions[batch[k].second])));
    }
    topology.batches.push_back({begin, static_cast<std::uint32_t>(first.size())});
    topology.batchKinds.push_back(static_cast<std::uint8_t>(kind));
    topology.batchRest.push_back(0.0f);  // unused: restLength holds each link's
  }
}

void buildConstraints(const MeshLinks& meshLinks, const std::vector<Vec3>& positions, ClothTopology& topology) {
  std::vector<std::uint32_t> first, second;
  std::vector<float> rest;
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    std::vector<Link> family;
    for (const Link& link : meshLinks.links)
      if (link.kind == kind) family.push_back(link);
    topology.ranges[kind].begin = static_cast<std::uint32_t>(first.size());
    colourFamily(std::move(family), positions.size(), topology, first, second, rest, positions,
                 static_cast<ConstraintKind>(kind));
    topology.ranges[kind].end = static_cast<std::uint32_t>(first.size());
  }
  topology.first = AlignedArray<std::uint32_t>(first.size());
  topology.second = AlignedArray<std::uint32_t>(second.size());
  topology.restLength = AlignedArray<float>(rest.size());
  std::copy(first.begin(), first.end(), topology.first.data());
  std::copy(second.begin(), second.end(), topology.second.data());
  std::copy(rest.begin(), rest.end(), topology.restLength.data());
  buildTileRuns(topology);
  std::uint64_t gathered = 0;
  for (const ConstraintRun& run : topology.runs)
    if (run.stride == 0) gathered += run.count;
  topology.interleavedSweep = 2 * gathered > topology.constraintCount();
}

// Each particle's structural and shear links, both ways (what carries a free cloth along a sphere).
void buildParticleLinks(ClothTopology& topology, std::size_t particles) {
  std::vector<std::uint32_t> count(particles + 1, 0);
  const std::uint32_t end = topology.ranges[static_cast<int>(ConstraintKind::Shear)].end;
  for (std::uint32_t c = 0; c < end; ++c) {
    ++count[topology.first[c] + 1];
    ++count[topology.second[c] + 1];
  }
  for (std::size_t k = 0; k < particles; ++k) count[k + 1] += count[k];
  topology.linkStart = count;
  topology.linkOther.resize(count[particles]);
  topology.linkRest.resize(count[particles]);
  topology.linkKind.resize(count[particles]);
  const std::uint32_t shearBegin = topology.ranges[static_cast<int>(ConstraintKind::Shear)].begin;
  for (std::uint32_t c = 0; c < end; ++c) {
    const std::uint32_t ends[2] = {topology.first[c], topology.second[c]};
    for (int e = 0; e < 2; ++e) {
      const std::uint32_t slot = count[ends[e]]++;
      topology.linkOther[slot] = ends[1 - e];
      topology.linkRest[slot] = topology.restLength[c];
      topology.linkKind[slot] =
          static_cast<std::uint8_t>(c < shearBegin ? ConstraintKind::Structural : ConstraintKind::Shear);
    }
  }
}

// ---- Patches ---------------------------------------------------------------------------------------

// Triangles grouped by the cube of side kPatchCells spacings that holds their centre at rest: a
// patch stays compact in space however the mesh is shaped (the front and back of a skirt are
// different patches). Reorders the triangles so that each patch's are consecutive.
void buildPatches(const std::vector<Vec3>& positions, double spacing, ClothTopology& topology,
                  std::vector<std::uint32_t>& triangles, std::vector<std::uint32_t>* order = nullptr) {
  const double side = spacing * kPatchCells;
  const std::size_t count = triangles.size() / 3;
  using Key = std::array<std::int64_t, 3>;
  std::vector<std::pair<Key, std::uint32_t>> keys(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const Vec3 a = positions[triangles[3 * t]], b = positions[triangles[3 * t + 1]],
               c = positions[triangles[3 * t + 2]];
    const double centre[3] = {(double{a.x} + b.x + c.x) / 3.0, (double{a.y} + b.y + c.y) / 3.0,
                              (double{a.z} + b.z + c.z) / 3.0};
    keys[t] = {{static_cast<std::int64_t>(std::floor(centre[0] / side)),
                static_cast<std::int64_t>(std::floor(centre[1] / side)),
                static_cast<std::int64_t>(std::floor(centre[2] / side))},
               t};
  }
  std::sort(keys.begin(), keys.end());
  if (order != nullptr) {
    order->resize(count);
    for (std::size_t k = 0; k < count; ++k) (*order)[k] = keys[k].second;
  }
  std::vector<std::uint32_t> sorted;
  sorted.reserve(triangles.size());
  for (std::size_t begin = 0; begin < count;) {
    std::size_t end = begin;
    while (end < count && keys[end].first == keys[begin].first) ++end;
    ClothPatch patch;
    patch.triangleBegin = static_cast<std::uint32_t>(begin);
    patch.triangleEnd = static_cast<std::uint32_t>(end);
    patch.cornerBegin = static_cast<std::uint32_t>(topology.patchCorners.size());
    std::vector<std::uint32_t> corners;
    for (std::size_t k = begin; k < end; ++k) {
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t particle = triangles[3 * keys[k].second + c];
        sorted.push_back(particle);
        corners.push_back(particle);
      }
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    topology.patchCorners.insert(topology.patchCorners.end(), corners.begin(), corners.end());
    patch.cornerEnd = static_cast<std::uint32_t>(topology.patchCorners.size());
    topology.patches.push_back(patch);
    begin = end;
  }
  triangles = std::move(sorted);
}

// ---- Tethers ---------------------------------------------------------------------------------------

// The mesh as a weighted graph: its edges at their rest lengths and, across each edge shared by two
// triangles, the way over the two unfolded (a straight line on the surface, which edges alone would
// lengthen into a zigzag). Every way is no shorter than the particles' distance at rest, so a tether
// measured along them never pulls the cloth at rest.
struct SurfaceGraph {
  std::vector<std::uint32_t> start, other;
  std::vector<double> length;
  // The triangles at each particle: particle k's are entries [cornerStart[k], cornerStart[k + 1])
  // of cornerOf, each a triangle's first corner index into `triangles`.
  std::vector<std::uint32_t> cornerStart, cornerOf;
  const std::vector<Vec3>* positions = nullptr;
  const std::uint32_t* triangles = nullptr;
};

// The distance to a source through triangle (p, q, r) when p and q are d_p and d_q from it: the
// source unfolded into the triangle's plane, on the far side of edge pq from r, at those distances
// from p and q (the update of the fast marching method on triangle meshes, Kimmel and Sethian
// 1998). Valid only when the straight way from there to r crosses edge pq; otherwise, or when no
// point has those distances, infinity (the ways along edges then give r its distance).
double unfoldedSourceDistance(Vec3 p, Vec3 q, Vec3 r, double dp, double dq) {
  const double e[3] = {double{q.x} - p.x, double{q.y} - p.y, double{q.z} - p.z};
  const double f[3] = {double{r.x} - p.x, double{r.y} - p.y, double{r.z} - p.z};
  const double edge = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (!(edge > 0.0)) return std::numeric_limits<double>::infinity();
  const double rx = (f[0] * e[0] + f[1] * e[1] + f[2] * e[2]) / edge;  // r in the plane: along pq,
  const double ry = std::sqrt(std::max(0.0, f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - rx * rx));  // and off it
  const double sx = (dp * dp - dq * dq + edge * edge) / (2.0 * edge);
  const double sySq = dp * dp - sx * sx;
  if (!(sySq > 0.0) || !(ry > 0.0)) return std::numeric_limits<double>::infinity();
  const double sy = -std::sqrt(sySq);
  const double crossing = sx + (rx - sx) * (-sy / (ry - sy));  // where the way meets the line of pq
  if (crossing < 0.0 || crossing > edge) return std::numeric_limits<double>::infinity();
  return std::hypot(rx - sx, ry - sy);
}

SurfaceGraph surfaceGraph(const MeshLinks& links, const std::vector<Vec3>& positions,
                          const AlignedArray<std::uint32_t>& triangles) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, double>> ways;
  for (const auto& [a, b] : links.edges) ways.emplace_back(a, b, distanceOf(positions[a], positions[b]));
  for (const auto& way : links.acrossPairs)
    if (std::isfinite(std::get<2>(way))) ways.push_back(way);
  SurfaceGraph graph;
  graph.start.assign(positions.size() + 1, 0);
  for (const auto& [a, b, d] : ways) {
    ++graph.start[a + 1];
    ++graph.start[b + 1];
  }
  for (std::size_t k = 0; k < positions.size(); ++k) graph.start[k + 1] += graph.start[k];
  graph.other.resize(graph.start.back());
  graph.length.resize(graph.start.back());
  std::vector<std::uint32_t> next(graph.start.begin(), graph.start.end() - 1);
  for (const auto& [a, b, d] : ways) {
    graph.other[next[a]] = b;
    graph.length[next[a]++] = d;
    graph.other[next[b]] = a;
    graph.length[next[b]++] = d;
  }
  graph.positions = &positions;
  graph.triangles = triangles.data();
  graph.cornerStart.assign(positions.size() + 1, 0);
  for (std::size_t c = 0; c < triangles.size(); ++c) ++graph.cornerStart[triangles[c] + 1];
  for (std::size_t k = 0; k < positions.size(); ++k) graph.cornerStart[k + 1] += graph.cornerStart[k];
  graph.cornerOf.resize(triangles.size());
  std::vector<std::uint32_t> nextCorner(graph.cornerStart.begin(), graph.cornerStart.end() - 1);
  for (std::size_t c = 0; c < triangles.size(); ++c)
    graph.cornerOf[nextCorner[triangles[c]]++] = static_cast<std::uint32_t>(c - c % 3);
  return graph;
}

// Pinned particles in groups connected by mesh edges, each ascending, in the order of their first pin.
std::vector<std::vector<std::uint32_t>> pinGroups(const std::vector<std::uint8_t>& pinned, const MeshLinks& links) {
  SmallestRoot roots(pinned.size());
  for (const auto& [a, b] : links.edges)
    if (pinned[a] && pinned[b]) roots.join(a, b);
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<std::uint32_t> groupOf(pinned.size(), kNoParticle);
  for (std::uint32_t k = 0; k < pinned.size(); ++k) {
    if (!pinned[k]) continue;
    const std::uint32_t root = roots.find(k);
    if (groupOf[root] == kNoParticle) {
      groupOf[root] = static_cast<std::uint32_t>(groups.size());
      groups.emplace_back();
    }
    groups[groupOf[root]].push_back(k);
  }
  return groups;
}

// For every particle, the pin of `sources` nearest along the surface and how far it is (infinite,
// with the particle as its own anchor, where no way leads to one): a multi-source Dijkstra. Ties
// go to the smaller pin index.
void nearestPinsAlongSurface(const SurfaceGraph& graph, const std::vector<std::uint32_t>& sources,
                             std::vector<std::uint32_t>& anchor, std::vector<float>& distanceOut) {
  const std::size_t count = graph.start.size() - 1;
  std::vector<double> distance(count, std::numeric_limits<double>::infinity());
  anchor.resize(count);
  std::iota(anchor.begin(), anchor.end(), 0u);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  for (std::uint32_t k : sources) {
    distance[k] = 0.0;
    frontier.push({0.0, k});
  }
  while (!frontier.empty()) {
    const double d = frontier.top().first;  // not a structured binding: the lambda below captures it
    const std::uint32_t k = frontier.top().second;
    frontier.pop();
    if (d > distance[k]) continue;
    auto reach = [&](std::uint32_t n, double through) {
      if (through < distance[n] || (through == distance[n] && anchor[k] < anchor[n])) {
        distance[n] = through;
        anchor[n] = anchor[k];
        frontier.push({through, n});
      }
    };
    for (std::uint32_t e = graph.start[k]; e < graph.start[k + 1]; ++e) reach(graph.other[e], d + graph.length[e]);
    // Straight ways across triangles from a corner reached from the same pin: on a flat part of
    // the cloth they give the distance in a straight line, where the edges zigzag (up to 8 % longer
    // on a grid, which would leave a curtain's tethers slack).
    const std::vector<Vec3>& x = *graph.positions;
    for (std::uint32_t c = graph.cornerStart[k]; c < graph.cornerStart[k + 1]; ++c) {
      const std::uint32_t* t = graph.triangles + graph.cornerOf[c];
      for (int side = 0; side < 3; ++side) {
        const std::uint32_t n = t[side], m = t[(side + 1) % 3];
        if (n == k || m == k) continue;
        for (const auto& [known, far] : {std::pair{n, m}, std::pair{m, n}}) {
          if (anchor[known] != anchor[k] || !(distance[known] < std::numeric_limits<double>::infinity())) continue;
          const double through = unfoldedSourceDistance(x[k], x[known], x[far], d, distance[known]);
          if (through < distance[far]) reach(far, through);
        }
      }
    }
  }
  distanceOut.resize(count);
  for (std::size_t k = 0; k < count; ++k) distanceOut[k] = static_cast<float>(distance[k]);
}

// Whether the mesh at rest is a flat, convex sheet: every vertex of a triangle within a
// hundred-thousandth of the mesh's size of one plane, the triangles all facing one way, and their
// area that of the convex hull of their corners in that plane (a hole, a notch or a fold makes it
// less or more). Then the straight distance of any two of its points is their distance along it,
// and tethers may be measured straight across it (layTethersAcross).
bool isFlatConvexSheet(const std::vector<Vec3>& positions, const AlignedArray<std::uint32_t>& triangles) {
  if (triangles.size() < 3) return false;
  double nx = 0.0, ny = 0.0, nz = 0.0, area = 0.0;
  const auto vertexOf = [&](std::size_t c) {
    const Vec3& p = positions[triangles[c]];
    return std::array<double, 3>{p.x, p.y, p.z};
  };
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const auto a = vertexOf(t), b = vertexOf(t + 1), c = vertexOf(t + 2);
    const double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, f[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
    nx += n[0], ny += n[1], nz += n[2];
    area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  const double facing = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(facing > 0.0) || facing < area * (1.0 - 1e-6)) return false;  // (both twice the area)
  nx /= facing, ny /= facing, nz /= facing;
  // Two axes in the plane, and every corner's place in it and height over it.
  const double ux[3] = {std::fabs(nx) < 0.9 ? 1.0 : 0.0, std::fabs(nx) < 0.9 ? 0.0 : 1.0, 0.0};
  double u[3] = {ux[1] * nz - ux[2] * ny, ux[2] * nx - ux[0] * nz, ux[0] * ny - ux[1] * nx};
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u) x /= ul;
  const double v[3] = {ny * u[2] - nz * u[1], nz * u[0] - nx * u[2], nx * u[1] - ny * u[0]};
  const auto origin = vertexOf(0);
  std::vector<std::array<double, 2>> planar;
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, size = 0.0;
  for (std::size_t c = 0; c < triangles.size(); ++c) {
    const auto p = vertexOf(c);
    const double d[3] = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    const double height = d[0] * nx + d[1] * ny + d[2] * nz;
    lowest = std::min(lowest, height), highest = std::max(highest, height);
    planar.push_back({d[0] * u[0] + d[1] * u[1] + d[2] * u[2], d[0] * v[0] + d[1] * v[1] + d[2] * v[2]});
    size = std::max(size, std::hypot(planar.back()[0], planar.back()[1]));
  }
  if (highest - lowest > 1e-5 * size) return false;
  // The convex hull's area (Andrew's monotone chain) against the triangles'.
  std::sort(planar.begin(), planar.end());
  planar.erase(std::unique(planar.begin(), planar.end()), planar.end());
  const auto turn = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t i = 0; i < planar.size(); ++i) {
      const auto& p = planar[pass == 0 ? i : planar.size() - 1 - i];
      while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 0.0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
  }
  double hullArea = 0.0;  // twice it
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& p = hull[i];
    const auto& q = hull[(i + 1) % hull.size()];
    hullArea += p[0] * q[1] - p[1] * q[0];
  }
  return std::fabs(std::fabs(hullArea) - area) <= 1e-5 * area;
}

// Most particle-pin-pin triples thinnestLensPins measures (a few tenths of a second).
constexpr std::size_t kLensPairBudget = std::size_t{1} << 24;

// For every particle of a flat, convex sheet, the pin of `group` that makes the thinnest lens with a
// pin on the particle's far side: the least |k - a| + |k - q| - |a - q| over pairs of pins (a, q)
// with dot(q - k, a - k) < 0 at rest. A grid's particle lies on the line between its nearest pin and
// the one across its row; a mesh's seldom does, and the pair round it whose line passes nearest it
// holds it in a thinner lens than its nearest pin and the best across from that. Past
// kLensPairBudget triples, the first pins of the pairs are every s-th of the group and the nearest,
// s the least that keeps within it; where the nearest alone would pass it (the 50,311-vertex disc
// pinned round its 774 rim vertices), the nearest pin. The nearest pin for the pins.
std::vector<std::uint32_t> thinnestLensPins(const std::vector<std::uint32_t>& group,
                                            const std::vector<std::uint32_t>& nearest, const std::vector<Vec3>& rest) {
  const std::size_t pairs = group.size() * rest.size();
  if (2 * pairs > kLensPairBudget) return nearest;
  const std::size_t stride = (pairs * group.size() + kLensPairBudget - 1) / kLensPairBudget;
  std::vector<std::uint32_t> best(nearest);
  for (std::size_t k = 0; k < rest.size(); ++k) {
    if (nearest[k] == k) continue;
    double thinnest = std::numeric_limits<double>::infinity();
    const auto tryFirst = [&](std::uint32_t a) {
      const Vec3 toA = rest[a] - rest[k];
      const double toAk = distanceOf(rest[a], rest[k]);
      for (std::uint32_t q : group) {
        if (!(dot(rest[q] - rest[k], toA) < 0.0f)) continue;
        const double slack = toAk + distanceOf(rest[q], rest[k]) - distanceOf(rest[q], rest[a]);
        if (slack < thinnest) {
          thinnest = slack;
          best[k] = a;
        }
      }
    };
    tryFirst(nearest[k]);
    for (std::size_t g = 0; g < group.size(); g += stride) tryFirst(group[g]);
  }
  return best;
}

void buildTethers(const MeshLinks& links, const std::vector<Vec3>& positions, const std::vector<std::uint8_t>& pinned,
                  ClothTopology& topology) {
  std::vector<std::vector<std::uint32_t>> groups = pinGroups(pinned, links);
  if (groups.empty()) return;
  if (groups.size() > kMaxPinGroups) {
    std::vector<std::uint32_t> all;
    for (const auto& group : groups) all.insert(all.end(), group.begin(), group.end());
    std::sort(all.begin(), all.end());
    groups.assign(1, all);
  }
  const SurfaceGraph graph = surfaceGraph(links, positions, topology.triangles);
  std::vector<std::vector<std::uint32_t>> anchors(groups.size());
  std::vector<std::vector<float>> distances(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) nearestPinsAlongSurface(graph, groups[g], anchors[g], distances[g]);
  // A flat, convex sheet pinned in one group (round its border, a ring) is held by the pins across
  // too, as a grid is: along the surface alone, a disc 2 m across pinned at its rim sagged 13 to 18 cm
  // under its weight and a ball at 1 x 10 and 4 x 2, and the ball slid 4 to 10 % past where Coulomb
  // friction stops it. (Where the cloth is curved or concave the straight distance to a pin across
  // is shorter than the way along it, and would pull it straight.)
  if (groups.size() == 1 && isFlatConvexSheet(positions, topology.triangles) &&
      layTethersAcross(topology, groups[0], thinnestLensPins(groups[0], anchors[0], positions), positions, 0, 0)) {
    shortenTethersOnLines(topology, positions);
    return;
  }
  const auto along = [&](std::size_t g, std::uint32_t k) { return distances[g][k]; };
  layTethers(
      topology, positions.size(), groups.size(), [&](std::size_t g, std::uint32_t k) { return anchors[g][k]; }, along,
      along);
  shortenTethersOnLines(topology, positions);
}

// ---- Masses ----------------------------------------------------------------------------------------

// Each particle's share of the area (a third of each triangle it is a corner of), scaled to `mass`
// in all; or the definition's vertex masses, welded vertices added up.
std::vector<float> particleMasses(const MeshClothDef& def, const CleanedMesh& mesh, const ScanOrder& order,
                                  const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& triangles,
                                  double& area) {
  std::vector<double> mass(positions.size(), 0.0);
  area = 0.0;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const Vec3 a = positions[triangles[t]], b = positions[triangles[t + 1]], c = positions[triangles[t + 2]];
    const double x[3] = {double{b.x} - a.x, double{b.y} - a.y, double{b.z} - a.z};
    const double y[3] = {double{c.x} - a.x, double{c.y} - a.y, double{c.z} - a.z};
    const double n[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    const double triangleArea = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    area += triangleArea;
    for (int k = 0; k < 3; ++k) mass[triangles[t + k]] += triangleArea / 3.0;
  }
  if (!def.vertexMasses.empty()) {
    std::fill(mass.begin(), mass.end(), 0.0);
    for (std::size_t v = 0; v < def.positions.size(); ++v) {
      const std::uint32_t particle = order.particleOf[mesh.weldedTo[v]];
      if (particle != kNoParticle) mass[particle] += def.vertexMasses[v];
    }
  } else {
    for (double& m : mass) m *= def.mass / area;
  }
  return {mass.begin(), mass.end()};
}

}  // namespace

// Colours the hinges greedily (the smallest colour free at all four corners, in the order of
// their lowest corner) and orders each batch by tile, with the rest angles of the rest shape.
void buildHinges(const std::vector<std::array<std::uint32_t, 4>>& hinges, const std::vector<Vec3>& positions,
                 ClothTopology& topology) {
  if (hinges.empty()) return;
  auto lowest = [](const std::array<std::uint32_t, 4>& h) { return std::min({h[0], h[1], h[2], h[3]}); };
  std::vector<std::uint32_t> order(hinges.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t p, std::uint32_t q) { return lowest(hinges[p]) < lowest(hinges[q]); });
  TakenColours taken(positions.size());
  std::vector<std::vector<std::uint32_t>> batches;
  for (std::uint32_t h : order) {
    std::uint32_t colour = 0;
    auto free = [&](std::uint32_t c) {
      for (std::uint32_t corner : hinges[h])
        if (taken.taken(corner, c)) return false;
      return true;
    };
    while (!free(colour)) ++colour;
    for (std::uint32_t corner : hinges[h]) taken.take(corner, colour);
    if (batches.size() <= colour) batches.resize(colour + 1);
    batches[colour].push_back(h);  // in lowest-corner order, so in tile order
  }
  topology.hingeBatches = static_cast<std::uint32_t>(batches.size());
  topology.hingeCorners = AlignedArray<std::uint32_t>(4 * hinges.size());
  topology.hingeRest = AlignedArray<float>(hinges.size());
  topology.hingeTiles.assign(std::size_t{topology.hingeBatches} * topology.tileCount + 1, 0);
  std::uint32_t next = 0;
  for (std::uint32_t b = 0; b < topology.hingeBatches; ++b) {
    std::uint32_t tile = 0;
    topology.hingeTiles[std::size_t{b} * topology.tileCount] = next;
    for (std::uint32_t h : batches[b]) {
      const std::uint32_t t = tileOf(topology, lowest(hinges[h]));
      for (; tile < t; ++tile) topology.hingeTiles[std::size_t{b} * topology.tileCount + tile + 1] = next;
      const std::array<std::uint32_t, 4>& c = hinges[h];
      std::copy(c.begin(), c.end(), topology.hingeCorners.data() + 4 * std::size_t{next});
      topology.hingeRest[next] =
          static_cast<float>(hingeAngle(positions[c[0]], positions[c[1]], positions[c[2]], positions[c[3]]));
      ++next;
    }
    for (; tile + 1 < topology.tileCount; ++tile)
      topology.hingeTiles[std::size_t{b} * topology.tileCount + tile + 1] = next;
  }
  topology.hingeTiles.back() = next;
}

MeshCloth buildMeshCloth(const MeshClothDef& def, std::uint32_t tileParticles) {
  CleanedMesh mesh;
  const char* error = cleanMesh(def, mesh);
  DRAPE_ASSERT(*error == '\0', error);
  const double spacing = medianEdge(def.positions, mesh.triangles);
  const ScanOrder order = scanOrder(def, mesh, spacing);

  MeshCloth cloth;
  ClothTopology& topology = cloth.topology;
  for (std::uint32_t v : order.vertexOf) cloth.positions.push_back(def.positions[v]);
  std::vector<std::uint32_t> triangles;
  for (std::uint32_t v : mesh.triangles) triangles.push_back(order.particleOf[v]);
  topology.vertexParticle.resize(def.positions.size());
  for (std::size_t v = 0; v < def.positions.size(); ++v)
    topology.vertexParticle[v] = order.particleOf[mesh.weldedTo[v]];

  const MeshLinks links = buildLinks(cloth.positions, triangles, def);
  std::int64_t span = 1;
  for (const auto& [a, b] : links.edges) span = std::max(span, order.row[b] - order.row[a]);
  for (const Link& link : links.links) span = std::max(span, order.row[link.second] - order.row[link.first]);
  for (const std::array<std::uint32_t, 4>& hinge : links.hinges) {
    std::int64_t low = order.row[hinge[0]], high = low;
    for (std::uint32_t corner : hinge) {
      low = std::min(low, order.row[corner]);
      high = std::max(high, order.row[corner]);
    }
    span = std::max(span, high - low);
  }
  buildTiles(order.row, span, tileParticles > 0 ? tileParticles : kMeshTileParticles, topology);
  buildConstraints(links, cloth.positions, topology);
  for (std::uint32_t c = 0; c < topology.constraintCount(); ++c) {
    DRAPE_ASSERT(tileOf(topology, topology.second[c]) <= tileOf(topology, topology.first[c]) + 1,
                 "a link reaches at most into the next tile");
  }
  buildHinges(links.hinges, cloth.positions, topology);
  buildParticleLinks(topology, cloth.positions.size());

  cloth.mass = particleMasses(def, mesh, order, cloth.positions, triangles, cloth.area);
  buildPatches(cloth.positions, spacing, topology, triangles);
  topology.triangles = AlignedArray<std::uint32_t>(triangles.size());
  std::copy(triangles.begin(), triangles.end(), topology.triangles.data());

  cloth.pinned.assign(cloth.positions.size(), 0);
  for (std::uint32_t v : def.pinned) {
    const std::uint32_t particle = topology.vertexParticle[v];
    if (particle != kNoParticle) cloth.pinned[particle] = 1;
  }
  if (def.tethers) buildTethers(links, cloth.positions, cloth.pinned, topology);
  return cloth;
}

ClothTopology buildTornTopology(const TornMesh& torn, std::vector<std::uint32_t>& order) {
  const std::vector<Vec3>& rest = *torn.rest;
  const auto particles = static_cast<std::uint32_t>(rest.size());
  MeshClothDef def;  // what buildLinks reads of a definition
  def.structural = torn.params[0];
  def.shear = torn.params[1];
  def.bend = torn.params[2];
  def.bendModel = torn.bendModel;
  ClothTopology topology;
  std::vector<std::uint32_t> triangles = *torn.triangles;
  const MeshLinks links = buildLinks(rest, triangles, def, torn.diagonalsAreShear);
  // One tile: the split copies come after the particles as built, so a link may join particles
  // far apart in index, and no cut into rows keeps links within neighbouring tiles.
  topology.tileStart = {0, particles};
  topology.tileCount = 1;
  buildConstraints(links, rest, topology);
  buildHinges(links.hinges, rest, topology);
  buildParticleLinks(topology, particles);
  order.clear();
  if (!triangles.empty()) buildPatches(rest, medianEdge(rest, triangles), topology, triangles, &order);
  topology.triangles = AlignedArray<std::uint32_t>(triangles.size());
  std::copy(triangles.begin(), triangles.end(), topology.triangles.data());
  if (torn.tethers) buildTethers(links, rest, *torn.pinned, topology);
  return topology;
}

}  // namespace drape
