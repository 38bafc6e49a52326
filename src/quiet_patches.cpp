#include "quiet_patches.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "boxes.h"
#include "triangle_normals.h"

namespace drape {
namespace {

// 60 degrees, the spread of a smooth neighbourhood's normals: its cosine and sine.
constexpr float kCosSmooth = 0.5f;
constexpr float kSinSmooth = 0.8660254f;
// A patch's side: a resting particle's box reaches 1.25 thicknesses round it (self_collision.cpp's
// slack), and a patch's particles stray from its cube by up to an edge (its triangles are placed by
// their centres), so the boxes of two patches a patch apart at rest stay apart when the cube is
// wider than 2.5 thicknesses and two edges.
constexpr float kPatchSideInThicknesses = 3.0f;
constexpr float kPatchSideInEdges = 2.0f;
constexpr float kFarthestCube = 1 << 30;
// Room for this many overlapping pairs a patch (a patch's box overlaps its neighbours' and, where
// the cloth folds, a few more); past it every patch counts as reached.
constexpr std::size_t kOverlapsPerPatch = 16;
// Patches of the second ring whose particles lie this near at rest are neighbours too.
constexpr float kTouchingInThicknesses = 2.0f;

float meanRestEdge(const Cloth& cloth) {
  const ClothTopology& topology = *cloth.topology;
  double sum = 0.0;
  for (std::uint32_t t = 0; t < topology.triangleCount(); ++t) {
    const std::uint32_t* c = &topology.triangles[3 * t];
    const Vec3 a = restPositionOf(cloth, c[0]), b = restPositionOf(cloth, c[1]), d = restPositionOf(cloth, c[2]);
    sum += length(b - a) + length(d - b) + length(a - d);
  }
  return topology.triangleCount() > 0 ? static_cast<float>(sum / (3.0 * topology.triangleCount())) : 0.0f;
}

int cubeOf(float value, float inverseSide) {
  const float cube = std::floor(value * inverseSide);
  return static_cast<int>(std::clamp(cube, -kFarthestCube, kFarthestCube));
}

// The patches of one cloth: its triangles grouped by the cube that holds their centre at rest, in
// the order of the cubes (x, then y, then z), each patch's triangles ascending.
void makePatches(const Cloth& cloth, std::uint32_t clothIndex, std::uint32_t& patchCount,
                 std::vector<std::uint32_t>& starts, std::vector<std::uint32_t>& members,
                 std::vector<std::uint32_t>& clothOfPatch) {
  const ClothTopology& topology = *cloth.topology;
  const float side = kPatchSideInThicknesses * cloth.thickness + kPatchSideInEdges * meanRestEdge(cloth);
  const float inverseSide = side > 0.0f && std::isfinite(side) ? 1.0f / side : 1.0f;
  struct Keyed {
    int x, y, z;
    std::uint32_t triangle;
  };
  std::vector<Keyed> keyed(topology.triangleCount());
  for (std::uint32_t t = 0; t < topology.triangleCount(); ++t) {
    const std::uint32_t* c = &topology.triangles[3 * t];
    const Vec3 centre =
        (restPositionOf(cloth, c[0]) + restPositionOf(cloth, c[1]) + restPositionOf(cloth, c[2])) * (1.0f / 3.0f);
    keyed[t] = {cubeOf(centre.x, inverseSide), cubeOf(centre.y, inverseSide), cubeOf(centre.z, inverseSide), t};
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return std::tie(a.x, a.y, a.z, a.triangle) < std::tie(b.x, b.y, b.z, b.triangle);
  });
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const bool newCube = i == 0 || std::tie(keyed[i].x, keyed[i].y, keyed[i].z) !=
                                       std::tie(keyed[i - 1].x, keyed[i - 1].y, keyed[i - 1].z);
    if (newCube) {
      starts.push_back(static_cast<std::uint32_t>(members.size()));
      clothOfPatch.push_back(clothIndex);
      ++patchCount;
    }
    members.push_back(keyed[i].triangle);
  }
}

// Whether two boxes come within `distance` of each other along every axis (the same both ways round,
// so that neighbours are neighbours of each other).
bool areWithin(const Aabb& a, const Aabb& b, float distance) {
  return a.min.x - b.max.x <= distance && b.min.x - a.max.x <= distance && a.min.y - b.max.y <= distance &&
         b.min.y - a.max.y <= distance && a.min.z - b.max.z <= distance && b.min.z - a.max.z <= distance;
}

// Each patch's neighbours among the patches of one cloth (from firstPatch on), through the
// particles they share, and its particles (appended to particleStart and particles).
void findNeighbours(QuietPatches& patches, const Cloth& cloth, std::uint32_t firstPatch, std::uint32_t endPatch,
                    std::vector<std::uint32_t>& particleStart, std::vector<std::uint32_t>& particles) {
  const ClothTopology& topology = *cloth.topology;
  std::vector<std::vector<std::uint32_t>> patchesOf(cloth.particles.size());
  for (std::uint32_t p = firstPatch; p < endPatch; ++p) {
    for (std::uint32_t i = patches.patchStart[p]; i < patches.patchStart[p + 1]; ++i) {
      const std::uint32_t t = patches.patchTriangles[i];
      for (int e = 0; e < 3; ++e) {
        std::vector<std::uint32_t>& list = patchesOf[topology.triangles[3 * t + e]];
        if (list.empty() || list.back() != p) list.push_back(p);
      }
    }
  }
  // Each patch's particles, ascending: the particles in order, each appended to its patches.
  std::vector<std::vector<std::uint32_t>> members(endPatch - firstPatch);
  for (std::uint32_t k = 0; k < patchesOf.size(); ++k) {
    for (std::uint32_t p : patchesOf[k]) members[p - firstPatch].push_back(k);
  }
  for (const std::vector<std::uint32_t>& list : members) {
    particles.insert(particles.end(), list.begin(), list.end());
    particleStart.push_back(static_cast<std::uint32_t>(particles.size()));
  }
  // The patches sharing a particle with each (itself included).
  std::vector<std::vector<std::uint32_t>> around(endPatch - firstPatch);
  for (const std::vector<std::uint32_t>& list : patchesOf) {
    for (std::uint32_t p : list) around[p - firstPatch].insert(around[p - firstPatch].end(), list.begin(), list.end());
  }
  for (std::vector<std::uint32_t>& list : around) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  // And those of theirs that touch it at rest: patches meeting at a corner may share no particle
  // (where the triangles' diagonals run the other way), yet lie against each other.
  std::vector<Aabb> restBox(endPatch - firstPatch, kEmptyBox);
  for (std::uint32_t k = 0; k < patchesOf.size(); ++k) {
    const Vec3 r = restPositionOf(cloth, k);
    for (std::uint32_t p : patchesOf[k]) restBox[p - firstPatch] = unionOf(restBox[p - firstPatch], boxOf(r, r, 0.0f));
  }
  const float touch = kTouchingInThicknesses * cloth.thickness;
  for (std::uint32_t k = 0; k < around.size(); ++k) {
    std::vector<std::uint32_t> list = around[k];
    for (std::uint32_t q : around[k]) {
      for (std::uint32_t r : around[q - firstPatch]) {
        if (areWithin(restBox[k], restBox[r - firstPatch], touch)) list.push_back(r);
      }
    }
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (std::uint32_t q : list) {
      if (q != firstPatch + k) patches.neighbours.push_back(q);
    }
    patches.neighbourStart.push_back(static_cast<std::uint32_t>(patches.neighbours.size()));
  }
}

bool isNeighbour(const QuietPatches& patches, std::uint32_t p, std::uint32_t q) {
  const auto begin = patches.neighbours.begin() + patches.neighbourStart[p];
  const auto end = patches.neighbours.begin() + patches.neighbourStart[p + 1];
  return std::binary_search(begin, end, q);
}

Aabb translated(const Aabb& box, Vec3 by) { return {box.min + by, box.max + by}; }

// Whether some particle of patch q may come within `thickness` of one of patch p in the step: in the
// frame moving with p, p's particles stay in p's drift box, and q's in q's drift box carried along
// by q's motion relative to p's.
bool mayMeet(const QuietPatches& patches, std::uint32_t p, std::uint32_t q, float thickness) {
  const Aabb& mine = patches.drift[p];
  const Aabb grown{mine.min - Vec3{thickness, thickness, thickness}, mine.max + Vec3{thickness, thickness, thickness}};
  const Aabb& theirs = patches.drift[q];
  return grown.overlaps(unionOf(theirs, translated(theirs, patches.meanMove[q] - patches.meanMove[p])));
}

// A quiet patch p whose box overlaps that of patch q, not its neighbour, is not quiet when their
// particles may meet.
void testOverlap(QuietPatches& patches, std::uint32_t p, std::uint32_t q, float thickness) {
  if (patches.quiet[p] && mayMeet(patches, p, q, thickness)) patches.quiet[p] = 0;
}

// The axis along which the patches' centres spread farthest.
int widestAxis(const QuietPatches& patches) {
  Aabb centres = kEmptyBox;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p)
    centres = unionOf(centres, boxOf(patches.centre[p], patches.centre[p], 0.0f));
  const Vec3 side = centres.max - centres.min;
  return side.x >= side.y && side.x >= side.z ? 0 : (side.y >= side.z ? 1 : 2);
}

float along(const Vec3& v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

// Tests every pair of patches whose boxes overlap, once (testOverlap both ways): the boxes are
// sorted by their low ends along the widest axis (insertion sort from the last step's order, which
// moves little), and each is swept against those that start before it ends. The boxes are copied in
// that order first, so that a sweep reads them one after another: a sheet lying across the axis
// meets a whole column of patches along it, and most fail on the other axes (a 256 x 256 curtain:
// 109,000 pairs swept, 7,000 overlapping). The quiet flags that
// come out do not depend on the order of the tests. Returns how many overlapping pairs with a quiet
// end it met (those that fit are in QuietPatches::overlapping).
std::size_t markOverlapping(QuietPatches& patches, float thickness) {
  std::size_t pairCount = 0;  // pairs with an end quiet while swept
  const int axis = widestAxis(patches);
  std::uint32_t* order = patches.order.data();
  const auto low = [&](std::uint32_t p) { return std::pair{along(patches.box[p].min, axis), p}; };
  for (std::uint32_t i = 1; i < patches.patchCount; ++i) {
    const std::uint32_t p = order[i];
    const auto key = low(p);
    std::uint32_t j = i;
    for (; j > 0 && key < low(order[j - 1]); --j) order[j] = order[j - 1];
    order[j] = p;
  }
  // The boxes in that order, by side: their low ends along the axis, ascending, and the rest.
  float* lows = patches.sortedLow.data();
  for (std::uint32_t i = 0; i < patches.patchCount; ++i) {
    const Aabb& box = patches.box[order[i]];
    lows[i] = along(box.min, axis);
    patches.sortedMinX[i] = box.min.x, patches.sortedMinY[i] = box.min.y, patches.sortedMinZ[i] = box.min.z;
    patches.sortedMaxX[i] = box.max.x, patches.sortedMaxY[i] = box.max.y, patches.sortedMaxZ[i] = box.max.z;
  }
  std::uint32_t* hits = patches.hits.data();
  for (std::uint32_t i = 0; i < patches.patchCount; ++i) {
    const Aabb box = patches.box[order[i]];
    // Those that start before this one ends along the axis, and of them, those whose boxes
    // overlap: without branches, as most do not.
    const auto end = static_cast<std::uint32_t>(
        std::upper_bound(lows + i + 1, lows + patches.patchCount, along(box.max, axis)) - lows);
    const float* minX = patches.sortedMinX.data();
    const float* minY = patches.sortedMinY.data();
    const float* minZ = patches.sortedMinZ.data();
    const float* maxX = patches.sortedMaxX.data();
    const float* maxY = patches.sortedMaxY.data();
    const float* maxZ = patches.sortedMaxZ.data();
    std::uint8_t* overlaps = patches.overlaps.data();
    for (std::uint32_t j = i + 1; j < end; ++j) {
      overlaps[j] = static_cast<std::uint8_t>((box.min.x <= maxX[j]) & (minX[j] <= box.max.x) & (box.min.y <= maxY[j]) &
                                              (minY[j] <= box.max.y) & (box.min.z <= maxZ[j]) & (minZ[j] <= box.max.z));
    }
    std::uint32_t found = 0;
    for (std::uint32_t j = i + 1; j < end; ++j) {
      hits[found] = j;
      found += overlaps[j];
    }
    const std::uint32_t p = order[i];
    for (std::uint32_t h = 0; h < found; ++h) {
      const std::uint32_t q = order[hits[h]];
      if (!(patches.quiet[p] || patches.quiet[q])) continue;
      // Kept for markReached: whether one of the two ends up not quiet is known after the sweep.
      if (pairCount < patches.overlapping.size()) patches.overlapping[pairCount] = {p, q};
      ++pairCount;
      if (isNeighbour(patches, p, q)) continue;  // (q's neighbours hold p too)
      testOverlap(patches, p, q, thickness);
      testOverlap(patches, q, p, thickness);
    }
  }
  return pairCount;
}

// Which patches hold particles that a search of the patches that are not quiet may meet: those
// patches, and every patch whose box overlaps one of them (QuietPatches::reached).
void markReached(QuietPatches& patches, std::size_t pairCount) {
  std::uint8_t* reached = patches.reached.data();
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) reached[p] = patches.quiet[p] ? 0 : 1;
  if (pairCount > patches.overlapping.size()) {  // more pairs than room: every patch may be met
    std::fill(reached, reached + patches.patchCount, std::uint8_t{1});
    return;
  }
  for (std::size_t i = 0; i < pairCount; ++i) {
    const auto [p, q] = patches.overlapping[i];
    if (!patches.quiet[p] || !patches.quiet[q]) reached[p] = reached[q] = 1;
  }
}

bool isSmooth(const QuietPatches& patches, std::uint32_t p) {
  if (patches.neighbourCos[p] > 1.0f) return false;
  for (std::uint32_t n = patches.neighbourStart[p]; n < patches.neighbourStart[p + 1]; ++n) {
    const std::uint32_t q = patches.neighbours[n];
    if (!(dot(patches.axis[p], patches.axis[q]) >= patches.neighbourCos[q])) return false;
  }
  return true;
}

// Every slot's unit normals at the step's start and where it is heading, a cloth's slots at a time
// (they are consecutive: its patches are), so that the SIMD lanes run full.
void unitNormalsOfSlots(QuietPatches& patches, std::span<const Cloth> cloths, std::span<const std::uint32_t> clothFirst,
                        const ParticleBounds& particles) {
  const TriangleCorners corners{patches.cornerA.data(), patches.cornerB.data(), patches.cornerC.data()};
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    std::uint32_t end = patches.patchFirst[c];
    while (end < patches.patchCount && patches.patchCloth[end] == c) ++end;
    const std::uint32_t begin = patches.patchStart[patches.patchFirst[c]], stop = patches.patchStart[end];
    const ParticleArrays& p = cloths[c].particles;
    unitNormals({p.x.data(), p.y.data(), p.z.data()}, corners, begin, stop, patches.nowX.data(), patches.nowY.data(),
                patches.nowZ.data());
    const std::uint32_t first = clothFirst[c];
    unitNormals({particles.headingX + first, particles.headingY + first, particles.headingZ + first}, corners, begin,
                stop, patches.headingX.data(), patches.headingY.data(), patches.headingZ.data());
  }
}

// A patch's mean normal, the cosine its neighbours' axes must reach (QuietPatches::neighbourCos) and
// the box of where its particles may reach.
void boundPatch(QuietPatches& patches, std::uint32_t patch, std::uint32_t clothFirst, const ParticleBounds& particles) {
  const std::uint32_t begin = patches.patchStart[patch], end = patches.patchStart[patch + 1];
  // Its triangles' unit normals, at the step's start and where it is heading (unitNormalsOfSlots).
  Vec3 sum{};
  for (std::uint32_t i = begin; i < end; ++i) {
    sum += Vec3{patches.nowX[i], patches.nowY[i], patches.nowZ[i]} +
           Vec3{patches.headingX[i], patches.headingY[i], patches.headingZ[i]};
  }
  const std::uint32_t* members = patches.patchParticles.data() + patches.particleStart[patch];
  const std::uint32_t memberCount = patches.particleStart[patch + 1] - patches.particleStart[patch];
  // One pass over its particles: a particle's sweep is the box of its start and its end grown by its
  // slack, so the patch's sweep is the union of the boxes round the starts (`starts`) and round the
  // ends (`ends`); and in the frame moving by the patch's mean move, the ends move back by it.
  Vec3 moves{};
  Aabb starts = kEmptyBox, ends = kEmptyBox;
  for (std::uint32_t i = 0; i < memberCount; ++i) {
    const std::uint32_t key = clothFirst + members[i];
    const Vec3 x = particles.position[key], move = particles.move[key];
    const float slack = particles.slack[key];
    moves += move;
    starts = unionOf(starts, boxOf(x, x, slack));
    ends = unionOf(ends, boxOf(x + move, x + move, slack));
  }
  const Aabb swept = unionOf(starts, ends);
  // The particles' reach boxes are their sweeps grown by the thickest thickness.
  const Vec3 grow{particles.thickest, particles.thickest, particles.thickest};
  const Aabb box{swept.min - grow, swept.max + grow};
  patches.box[patch] = box;
  patches.sweep[patch] = swept;
  const Vec3 meanMove = moves * (1.0f / static_cast<float>(std::max(memberCount, 1u)));
  const Aabb drift = unionOf(starts, translated(ends, Vec3{} - meanMove));
  patches.meanMove[patch] = meanMove;
  patches.drift[patch] = drift;
  patches.centre[patch] = (box.min + box.max) * 0.5f;
  const float length2 = lengthSquared(sum);
  if (!(length2 > 1e-12f)) {
    patches.axis[patch] = {};
    patches.neighbourCos[patch] = 2.0f;
    return;
  }
  const Vec3 axis = sum * (1.0f / std::sqrt(length2));
  // A collapsed triangle has no normal (zero): it counts as pointing anywhere.
  float least = 1.0f;
  for (std::uint32_t i = begin; i < end; ++i) {
    const Vec3 now{patches.nowX[i], patches.nowY[i], patches.nowZ[i]};
    const Vec3 next{patches.headingX[i], patches.headingY[i], patches.headingZ[i]};
    least = std::min(least, lengthSquared(now) > 0.0f ? dot(axis, now) : -1.0f);
    least = std::min(least, lengthSquared(next) > 0.0f ? dot(axis, next) : -1.0f);
  }
  // With h the half angle (cos h = least): smooth while h <= 60 degrees, and then the neighbours'
  // axes must be within 60 - h of this one: cos(60 - h) = cos 60 cos h + sin 60 sin h.
  patches.axis[patch] = axis;
  const float cosine = std::clamp(least, -1.0f, 1.0f);
  patches.neighbourCos[patch] =
      cosine >= kCosSmooth ? kCosSmooth * cosine + kSinSmooth * std::sqrt(1.0f - cosine * cosine) : 2.0f;
}

}  // namespace

void reserveQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths,
                         std::span<const std::uint32_t> clothFirst) {
  patches.triangleFirst.assign(cloths.size(), UINT32_MAX);
  patches.patchFirst.assign(cloths.size(), UINT32_MAX);
  std::uint32_t triangleCount = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    patches.triangleFirst[c] = triangleCount;
    triangleCount += cloths[c].topology->triangleCount();
  }
  std::vector<std::uint32_t> starts, members, clothOfPatch;
  std::uint32_t patchCount = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    patches.patchFirst[c] = patchCount;
    makePatches(cloths[c], c, patchCount, starts, members, clothOfPatch);
  }
  starts.push_back(static_cast<std::uint32_t>(members.size()));
  patches.patchCount = patchCount;
  patches.patchStart = AlignedArray<std::uint32_t>(starts.size());
  std::copy(starts.begin(), starts.end(), patches.patchStart.data());
  patches.patchTriangles = AlignedArray<std::uint32_t>(members.size());
  std::copy(members.begin(), members.end(), patches.patchTriangles.data());
  patches.patchCloth = AlignedArray<std::uint32_t>(clothOfPatch.size());
  std::copy(clothOfPatch.begin(), clothOfPatch.end(), patches.patchCloth.data());
  patches.neighbourStart.assign(1, 0u);
  patches.neighbours.clear();
  std::vector<std::uint32_t> particleStart(1, 0u), particles;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    std::uint32_t end = patches.patchFirst[c];
    while (end < patchCount && patches.patchCloth[end] == c) ++end;
    findNeighbours(patches, cloths[c], patches.patchFirst[c], end, particleStart, particles);
  }
  patches.particleStart = AlignedArray<std::uint32_t>(particleStart.size());
  std::copy(particleStart.begin(), particleStart.end(), patches.particleStart.data());
  patches.patchParticles = AlignedArray<std::uint32_t>(particles.size());
  std::copy(particles.begin(), particles.end(), patches.patchParticles.data());
  // (Padded by a SIMD block of zeros: self-collision's search reads a group's corners a block at a time.)
  patches.cornerA = AlignedArray<std::uint32_t>(triangleCount + 16);
  patches.cornerB = AlignedArray<std::uint32_t>(triangleCount + 16);
  patches.cornerC = AlignedArray<std::uint32_t>(triangleCount + 16);
  for (std::uint32_t p = 0; p < patchCount; ++p) {
    const ClothTopology& topology = *cloths[patches.patchCloth[p]].topology;
    for (std::uint32_t slot = patches.patchStart[p]; slot < patches.patchStart[p + 1]; ++slot) {
      const std::uint32_t* c = &topology.triangles[3 * patches.patchTriangles[slot]];
      patches.cornerA[slot] = c[0];
      patches.cornerB[slot] = c[1];
      patches.cornerC[slot] = c[2];
    }
  }
  for (AlignedArray<float>* side :
       {&patches.nowX, &patches.nowY, &patches.nowZ, &patches.headingX, &patches.headingY, &patches.headingZ}) {
    *side = AlignedArray<float>(triangleCount);
  }
  patches.axis = AlignedArray<Vec3>(patchCount);
  patches.centre = AlignedArray<Vec3>(patchCount);
  patches.neighbourCos = AlignedArray<float>(patchCount);
  patches.box = AlignedArray<Aabb>(patchCount);
  patches.sweep = AlignedArray<Aabb>(patchCount);
  patches.meanMove = AlignedArray<Vec3>(patchCount);
  patches.drift = AlignedArray<Aabb>(patchCount);
  patches.quiet = AlignedArray<std::uint8_t>(patchCount);
  patches.order = AlignedArray<std::uint32_t>(patchCount, Unfilled{});
  for (AlignedArray<float>* side : {&patches.sortedLow, &patches.sortedMinX, &patches.sortedMinY, &patches.sortedMinZ,
                                    &patches.sortedMaxX, &patches.sortedMaxY, &patches.sortedMaxZ}) {
    *side = AlignedArray<float>(patchCount, Unfilled{});
  }
  patches.hits = AlignedArray<std::uint32_t>(patchCount, Unfilled{});
  patches.overlaps = AlignedArray<std::uint8_t>(patchCount, Unfilled{});
  patches.overlapping = AlignedArray<QuietPatches::Pair>(kOverlapsPerPatch * patchCount, Unfilled{});
  patches.reached = AlignedArray<std::uint8_t>(patchCount);
  for (std::uint32_t p = 0; p < patchCount; ++p) patches.order[p] = p;
}

void findQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths, std::span<const std::uint32_t> clothFirst,
                      const ParticleBounds& particles) {
  patches.meanSweepSide = 0.0f;
  if (patches.patchCount == 0) return;
  unitNormalsOfSlots(patches, cloths, clothFirst, particles);
  double sweepSum = 0.0;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    boundPatch(patches, p, clothFirst[patches.patchCloth[p]], particles);
    sweepSum += largestSide(patches.sweep[p]);
  }
  patches.meanSweepSide = static_cast<float>(sweepSum / patches.patchCount);
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) patches.quiet[p] = isSmooth(patches, p) ? 1 : 0;
  // Patches that overlap one that is not their neighbour (or of another cloth) are not quiet.
  markReached(patches, markOverlapping(patches, particles.thickest));
}

}  // namespace drape
