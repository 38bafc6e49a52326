#include "tearing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "aerodynamics.h"
#include "colliders/collider_contacts.h"
#include "mesh_topology.h"

namespace drape {

void makeTearing(Cloth& cloth, std::vector<Vec3> rest, bool fromGrid, bool tethers, BendModel bendModel) {
  ClothTearing& tearing = cloth.tearing;
  tearing.rest = std::move(rest);
  tearing.builtParticles = static_cast<std::uint32_t>(cloth.particles.size());
  tearing.torn.reserve(cloth.topology->constraintCount());
  tearing.fromGrid = fromGrid;
  tearing.tethers = tethers;
  tearing.bendModel = bendModel;
}

namespace {

// What makes a link of one family tear, in squared lengths so that the check takes no root.
struct TearLimit {
  float strainFactor = INFINITY;  // (1 + tearStrain)^2: over it times rest^2, the link tears
  bool byForce = false;           // its force is checked too (compliant, multipliers kept)
  float multiplier = 0.0f;        // tearForce dt^2: |lambda| over it tears a stretched link
};

// Whether link c, of rest length `rest`, is over its limit: stretched past (1 + tearStrain) rest,
// or stretched at all and pulling harder than tearForce.
inline bool isOverLimit(const ParticleArrays& p, const ClothTopology& t, const float* lambda, std::uint32_t c,
                        float rest, const TearLimit& limit) {
  const std::uint32_t i = t.first[c], j = t.second[c];
  const float dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
  const float lengthSq = dx * dx + dy * dy + dz * dz, restSq = rest * rest;
  const bool byStretch = lengthSq > limit.strainFactor * restSq;
  const bool byForce = limit.byForce && lengthSq > restSq && std::fabs(lambda[c]) > limit.multiplier;
  return byStretch | byForce;
}

// The links of [begin, end) over their limit, appended to torn. A first pass only asks whether
// any is (no branch on each link: it vectorises), since almost always none is.
template <bool PerLink>
void findInBatch(const Cloth& cloth, std::uint32_t begin, std::uint32_t end, float batchRest, const TearLimit& limit,
                 std::vector<std::uint32_t>& torn) {
  const ClothTopology& t = *cloth.topology;
  const ParticleArrays& p = cloth.particles;
  const float* lambda = cloth.lambda.size() > 0 ? cloth.lambda.data() : nullptr;
  const float* restOf = t.restLength.data();
  bool any = false;
  for (std::uint32_t c = begin; c < end; ++c)
    any |= isOverLimit(p, t, lambda, c, PerLink ? restOf[c] : batchRest, limit);
  if (!any) return;
  for (std::uint32_t c = begin; c < end; ++c)
    if (isOverLimit(p, t, lambda, c, PerLink ? restOf[c] : batchRest, limit)) torn.push_back(c);
}

}  // namespace

std::uint32_t findTornLinks(Cloth& cloth, float dt) {
  ClothTearing& tearing = cloth.tearing;
  tearing.torn.clear();
  const ClothTopology& topology = *cloth.topology;
  const bool perLink = topology.restLength.size() > 0;
  for (std::size_t b = 0; b < topology.batches.size(); ++b) {
    const ConstraintParams& params = cloth.params[topology.batchKinds[b]];
    if (!params.tears()) continue;
    TearLimit limit;
    if (params.tearStrain > 0.0f) limit.strainFactor = (1.0f + params.tearStrain) * (1.0f + params.tearStrain);
    limit.byForce = params.tearForce > 0.0f && params.compliance > 0.0f && cloth.lambda.size() > 0;
    limit.multiplier = params.tearForce * dt * dt;  // |lambda| / dt^2 > force, without a division
    const ConstraintRange batch = topology.batches[b];
    if (perLink) {
      findInBatch<true>(cloth, batch.begin, batch.end, 0.0f, limit, tearing.torn);
    } else {
      findInBatch<false>(cloth, batch.begin, batch.end, topology.batchRest[b], limit, tearing.torn);
    }
  }
  std::sort(tearing.torn.begin(), tearing.torn.end());  // batches are in kind order, not index order
  return static_cast<std::uint32_t>(tearing.torn.size());
}

namespace {

// A triangle side by its edge: the two particles in ascending order, and the side (3t + e).
struct SideKey {
  std::uint32_t low = 0, high = 0, side = 0;
  friend bool operator<(const SideKey& a, const SideKey& b) {
    return std::tie(a.low, a.high, a.side) < std::tie(b.low, b.high, b.side);
  }
};

std::vector<SideKey> sidesByEdge(const std::vector<std::uint32_t>& triangles) {
  std::vector<SideKey> sides(triangles.size());
  for (std::uint32_t s = 0; s < triangles.size(); ++s) {
    const std::uint32_t a = triangles[s], b = triangles[s - s % 3 + (s % 3 + 1) % 3];
    sides[s] = {std::min(a, b), std::max(a, b), s};
  }
  std::sort(sides.begin(), sides.end());
  return sides;
}

// The sides of edge a-b: a range of `sides`.
std::pair<const SideKey*, const SideKey*> sidesOf(const std::vector<SideKey>& sides, std::uint32_t a, std::uint32_t b) {
  const SideKey low{std::min(a, b), std::max(a, b), 0}, high{std::min(a, b), std::max(a, b), UINT32_MAX};
  const auto first = std::lower_bound(sides.begin(), sides.end(), low);
  const auto last = std::upper_bound(first, sides.end(), high);
  return {sides.data() + (first - sides.begin()), sides.data() + (last - sides.begin())};
}

// The triangles at each particle, ascending: particle k's are entries [start[k], start[k + 1]).
struct TrianglesAt {
  std::vector<std::uint32_t> start, triangle;
};

TrianglesAt trianglesAt(const std::vector<std::uint32_t>& triangles, std::size_t particles) {
  TrianglesAt at;
  at.start.assign(particles + 1, 0);
  for (std::uint32_t k : triangles) ++at.start[k + 1];
  for (std::size_t k = 0; k < particles; ++k) at.start[k + 1] += at.start[k];
  at.triangle.resize(triangles.size());
  std::vector<std::uint32_t> next(at.start.begin(), at.start.end() - 1);
  for (std::size_t s = 0; s < triangles.size(); ++s)
    at.triangle[next[triangles[s]]++] = static_cast<std::uint32_t>(s / 3);
  return at;
}

// Marks the triangles a broken link belongs to: those with it as a side, or, for a link across
// an edge, the two triangles on that edge with its ends as their opposite corners.
void dropTrianglesOfLink(std::uint32_t a, std::uint32_t b, const std::vector<std::uint32_t>& triangles,
                         const std::vector<SideKey>& sides, const TrianglesAt& at, std::vector<std::uint8_t>& dropped) {
  const auto [first, last] = sidesOf(sides, a, b);
  if (first != last) {
    for (const SideKey* s = first; s != last; ++s) dropped[s->side / 3] = 1;
    return;
  }
  for (std::uint32_t e = at.start[a]; e < at.start[a + 1]; ++e) {
    const std::uint32_t t = at.triangle[e];
    const auto corner = static_cast<std::uint32_t>(
        std::find(triangles.begin() + 3 * t, triangles.begin() + 3 * t + 3, a) - triangles.begin() - 3 * t);
    // The side opposite a joins the next two corners.
    const auto [from, to] = sidesOf(sides, triangles[3 * t + (corner + 1) % 3], triangles[3 * t + (corner + 2) % 3]);
    for (const SideKey* s = from; s != to; ++s) {
      const std::uint32_t other = s->side / 3;
      const std::uint32_t* corners = triangles.data() + 3 * other;
      if (other == t || (corners[0] != b && corners[1] != b && corners[2] != b)) continue;
      dropped[t] = 1;
      dropped[other] = 1;
    }
  }
}

// The triangles not dropped, in their order.
std::vector<std::uint32_t> keptTriangles(const std::vector<std::uint32_t>& triangles,
                                         const std::vector<std::uint8_t>& dropped) {
  std::vector<std::uint32_t> kept;
  kept.reserve(triangles.size());
  for (std::size_t t = 0; t < dropped.size(); ++t)
    if (dropped[t] == 0) kept.insert(kept.end(), triangles.begin() + 3 * t, triangles.begin() + 3 * t + 3);
  return kept;
}

// Union-find over a particle's few triangles.
std::uint32_t rootOf(std::vector<std::uint32_t>& parent, std::uint32_t k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

// Splits particle k when its triangles fall into groups that share no side at k (they meet at k
// alone): the group of its first triangle keeps it, each other group (in the order of its first
// triangle) gets a new particle, appended to splitFrom, with its triangles' corners re-pointed to
// it. `particles` grows.
void splitParticle(std::uint32_t k, const TrianglesAt& at, std::vector<std::uint32_t>& triangles,
                   std::uint32_t& particles, std::vector<std::uint32_t>& splitFrom) {
  const std::uint32_t begin = at.start[k], count = at.start[k + 1] - begin;
  if (count < 2) return;
  std::vector<std::uint32_t> parent(count);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> reached;  // (other end of a side at k, local triangle)
  for (std::uint32_t local = 0; local < count; ++local) {
    const std::uint32_t t = at.triangle[begin + local];
    for (std::uint32_t e = 0; e < 3; ++e) {
      const std::uint32_t a = triangles[3 * t + e], b = triangles[3 * t + (e + 1) % 3];
      if (a != k && b != k) continue;
      const std::uint32_t other = a == k ? b : a;
      const auto it = std::find_if(reached.begin(), reached.end(), [&](const auto& r) { return r.first == other; });
      if (it == reached.end()) {
        reached.push_back({other, local});
      } else {
        const std::uint32_t x = rootOf(parent, it->second), y = rootOf(parent, local);
        parent[std::max(x, y)] = std::min(x, y);  // the smallest is the root: the group's first triangle
      }
    }
  }
  std::vector<std::uint32_t> particleOf(count, UINT32_MAX);
  for (std::uint32_t local = 0; local < count; ++local) {
    const std::uint32_t root = rootOf(parent, local);
    if (root == 0) continue;  // the first group keeps k
    if (particleOf[root] == UINT32_MAX) {
      particleOf[root] = particles++;
      splitFrom.push_back(k);
    }
    const std::uint32_t t = at.triangle[begin + local];
    for (std::uint32_t c = 3 * t; c < 3 * t + 3; ++c)
      if (triangles[c] == k) triangles[c] = particleOf[root];
  }
}

// Each particle's third of the rest area of every triangle it is a corner of, m^2.
std::vector<double> cornerAreas(const std::vector<Vec3>& rest, const std::vector<std::uint32_t>& triangles) {
  std::vector<double> area(rest.size(), 0.0);
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const Vec3 a = rest[triangles[t]], b = rest[triangles[t + 1]], c = rest[triangles[t + 2]];
    const double third = length(cross(b - a, c - a)) / 6.0;
    for (std::size_t k = 0; k < 3; ++k) area[triangles[t + k]] += third;
  }
  return area;
}

// The particles after a split: the existing ones, then a copy of each splitFrom entry with its
// position, previous position and carry (so its velocity), and the mass of a particle that split
// shared between it and its copies by the rest area of their triangles (tearing.h).
ParticleArrays splitParticles(const ParticleArrays& p, const std::vector<std::uint32_t>& splitFrom,
                              const std::vector<double>& area) {
  const std::size_t before = p.size();
  ParticleArrays result(before + splitFrom.size());
  const AlignedArray<float>* from[] = {&p.x,      &p.y,      &p.z,      &p.previousX,   &p.previousY,      &p.previousZ,
                                       &p.carryX, &p.carryY, &p.carryZ, &p.inverseMass, &p.baseInverseMass};
  AlignedArray<float>* to[] = {
      &result.x,      &result.y,      &result.z,      &result.previousX,   &result.previousY,      &result.previousZ,
      &result.carryX, &result.carryY, &result.carryZ, &result.inverseMass, &result.baseInverseMass};
  for (std::size_t a = 0; a < std::size(from); ++a) {
    std::copy(from[a]->data(), from[a]->data() + before, to[a]->data());
    for (std::size_t k = 0; k < splitFrom.size(); ++k) (*to[a])[before + k] = (*from[a])[splitFrom[k]];
  }
  std::vector<double> total(before, 0.0);  // of each particle that split: its area and its copies'
  for (std::size_t k = 0; k < splitFrom.size(); ++k) total[splitFrom[k]] += area[before + k];
  auto share = [&](std::size_t particle, std::uint32_t source) {
    const double whole = total[source] + area[source];
    result.inverseMass[particle] = static_cast<float>(p.inverseMass[source] * whole / area[particle]);
    result.baseInverseMass[particle] = static_cast<float>(p.baseInverseMass[source] * whole / area[particle]);
  };
  for (std::size_t k = 0; k < splitFrom.size(); ++k) share(before + k, splitFrom[k]);
  for (std::uint32_t source = 0; source < before; ++source)
    if (total[source] > 0.0) share(source, source);
  return result;
}

// Sizes what the cloth keeps per particle, constraint or triangle for its new topology.
void resizeClothArrays(Cloth& cloth) {
  const std::size_t particles = cloth.particles.size();
  const ParticleArrays& p = cloth.particles;
  cloth.lambda = AlignedArray<float>();
  allocateMultipliersIfCompliant(cloth);
  cloth.patchBounds.assign(cloth.topology->patches.size(), Aabb{});
  const std::size_t tethers = cloth.topology->tetherAnchor.size();
  cloth.anchorX = AlignedArray<float>(tethers);
  cloth.anchorY = AlignedArray<float>(tethers);
  cloth.anchorZ = AlignedArray<float>(tethers);
  updateTetherAnchors(cloth);
  cloth.interleaved = AlignedArray<float>(cloth.topology->interleavedSweep ? 4 * particles : 0);
  if (cloth.colliderContacts.contacts.size() > 0) {
    cloth.colliderContacts.contacts = AlignedArray<ColliderContact>(kMostPlanesPerParticle * particles, Unfilled{});
    cloth.colliderContacts.count = 0;
  }
  if (cloth.airflow.isMade()) {
    cloth.airflow = ClothAirflow();
    makeAirflow(cloth);
  }
  cloth.pinnedCount =
      static_cast<std::size_t>(std::count(p.inverseMass.data(), p.inverseMass.data() + particles, 0.0f));
  cloth.tearing.torn.clear();
  cloth.tearing.torn.reserve(cloth.topology->constraintCount());
  updateClothBounds(cloth);
}

}  // namespace

void tearLinks(Cloth& cloth, std::vector<std::uint32_t>& splitFrom) {
  ClothTearing& tearing = cloth.tearing;
  const ClothTopology& old = *cloth.topology;
  std::vector<std::uint32_t> triangles(old.triangles.data(), old.triangles.data() + old.triangles.size());
  auto particles = static_cast<std::uint32_t>(cloth.particles.size());
  {
    const std::vector<SideKey> sides = sidesByEdge(triangles);
    const TrianglesAt at = trianglesAt(triangles, particles);
    std::vector<std::uint8_t> dropped(triangles.size() / 3, 0);
    for (std::uint32_t c : tearing.torn)
      dropTrianglesOfLink(old.first[c], old.second[c], triangles, sides, at, dropped);
    triangles = keptTriangles(triangles, dropped);
    if (tearing.originalTriangle.empty()) {
      tearing.originalTriangle.resize(dropped.size());
      std::iota(tearing.originalTriangle.begin(), tearing.originalTriangle.end(), 0u);
    }
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t < dropped.size(); ++t)
      if (dropped[t] == 0) kept.push_back(tearing.originalTriangle[t]);
    tearing.originalTriangle = std::move(kept);
  }
  tearing.tornLinks += static_cast<std::int64_t>(tearing.torn.size());

  splitFrom.clear();
  const std::uint32_t before = particles;
  const TrianglesAt at = trianglesAt(triangles, particles);
  for (std::uint32_t k = 0; k < before; ++k) splitParticle(k, at, triangles, particles, splitFrom);
  if (tearing.original.empty()) {
    tearing.original.resize(before);
    std::iota(tearing.original.begin(), tearing.original.end(), 0u);
  }
  for (std::uint32_t source : splitFrom) {
    tearing.original.push_back(tearing.original[source]);
    tearing.rest.push_back(tearing.rest[source]);
  }
  cloth.particles = splitParticles(cloth.particles, splitFrom, cornerAreas(tearing.rest, triangles));

  std::vector<std::uint8_t> pinned(particles);
  for (std::uint32_t k = 0; k < particles; ++k)
    pinned[k] = static_cast<std::uint8_t>(cloth.particles.baseInverseMass[k] == 0.0f);
  TornMesh torn;
  torn.rest = &tearing.rest;
  torn.triangles = &triangles;
  torn.pinned = &pinned;
  torn.params = cloth.params;
  torn.bendModel = tearing.bendModel;
  torn.tethers = tearing.tethers;
  torn.diagonalsAreShear = tearing.fromGrid;
  std::vector<std::uint32_t> order;
  ClothTopology topology = buildTornTopology(torn, order);
  std::vector<std::uint32_t> originalTriangle(order.size());
  for (std::size_t t = 0; t < order.size(); ++t) originalTriangle[t] = tearing.originalTriangle[order[t]];
  tearing.originalTriangle = std::move(originalTriangle);
  topology.vertexParticle = old.vertexParticle;  // a vertex stays with the particle it became
  cloth.topology = std::make_shared<const ClothTopology>(std::move(topology));
  resizeClothArrays(cloth);
}

}  // namespace drape
