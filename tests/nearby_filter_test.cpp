// Self-collision's first pair tests (src/nearby_filter.h): of the particles near a patch, the filter
// keeps exactly those whose reach boxes overlap the triangle's sweep and that do not lie within the
// rest gap of a corner of their own cloth's triangle, in ascending order; of those pairs, the ones
// kept within reach are a superset of what the exact tests after them keep; a group's triangles are
// prepared and its particles taken apart exactly; and every SIMD level keeps the same.

#include "nearby_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "drape/simd.h"
#include "sphere_cloth.h"

namespace drape {
namespace {

// Boxes scattered round the query's, so that some overlap it on every side and some miss it by a
// hair; rest positions round its corners, some within the gap; two cloths.
NearbyParticles randomNearby(std::uint32_t count, unsigned seed, NearbyQuery& query) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), size(0.0f, 0.5f);
  query.box = {{-0.3f, -0.2f, -0.1f}, {0.3f, 0.2f, 0.1f}};
  query.cloth = 1;
  query.rest[0] = {0.0f, 0.0f, 0.0f};
  query.rest[1] = {0.1f, 0.0f, 0.0f};
  query.rest[2] = {0.0f, 0.1f, 0.0f};
  query.restGap2 = 0.05f * 0.05f;
  query.cornerBox = {{-0.2f, -0.1f, -0.05f}, {0.2f, 0.1f, 0.05f}};
  query.cornerMove = {0.1f, 0.0f, -0.05f};
  query.spread = 0.02f;
  query.thickness = 0.03f;
  query.slackOfTravel = 0.1f;
  query.slackOfThickness = 0.25f;
  NearbyParticles nearby;
  nearby.reserve(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    const Vec3 extent{size(random), size(random), size(random)};
    const Vec3 low = Vec3{unit(random), unit(random), unit(random)} * 0.6f - extent * 0.5f;
    const Aabb box{low, low + extent};
    const Vec3 rest = query.rest[k % 3] + Vec3{unit(random), unit(random), unit(random)} * 0.05f;
    const Vec3 position = Vec3{unit(random), unit(random), unit(random)} * 0.3f;
    const Vec3 move = Vec3{unit(random), unit(random), unit(random)} * (k % 4 == 0 ? 0.3f : 0.05f);
    nearby.add({1000 + k, k % 2, box, rest, position, move, k % 3 == 0 ? 0.05f : 0.01f});
  }
  return nearby;
}

bool overlaps(const NearbyParticles& p, std::uint32_t n, const Aabb& box) {
  return Aabb{{p.minX[n], p.minY[n], p.minZ[n]}, {p.maxX[n], p.maxY[n], p.maxZ[n]}}.overlaps(box);
}

// The particle's path relative to the triangle, grown by the thickness, the spread and the slack,
// meets the corners' box.
bool pathMeets(const NearbyParticles& p, std::uint32_t n, const NearbyQuery& q) {
  const Vec3 x{p.x[n], p.y[n], p.z[n]};
  const Vec3 rel = Vec3{p.moveX[n], p.moveY[n], p.moveZ[n]} - q.cornerMove;
  const float thickness = std::max(p.thickness[n], q.thickness);
  const float within = thickness + q.spread + q.slackOfTravel * length(rel) + q.slackOfThickness * thickness;
  const Vec3 to = x + rel;
  const Aabb path{{std::min(x.x, to.x) - within, std::min(x.y, to.y) - within, std::min(x.z, to.z) - within},
                  {std::max(x.x, to.x) + within, std::max(x.y, to.y) + within, std::max(x.z, to.z) + within}};
  return path.overlaps(q.cornerBox);
}

bool nearAtRest(const NearbyParticles& p, std::uint32_t n, const NearbyQuery& q) {
  for (const Vec3& corner : q.rest) {
    if (lengthSquared(corner - Vec3{p.restX[n], p.restY[n], p.restZ[n]}) < q.restGap2) return true;
  }
  return false;
}

TEST(NearbyFilter, KeepsTheOverlappingParticlesNotNextToTheTriangleAtRestInOrder) {
  NearbyQuery query;
  const NearbyParticles nearby = randomNearby(3000, 7, query);
  std::vector<std::uint32_t> out(nearby.count);
  const std::uint32_t found = filterNearbyScalar(nearby, query, out.data());
  std::vector<std::uint32_t> expected;
  int leftOutAtRest = 0, leftOutByBox = 0;
  for (std::uint32_t n = 0; n < nearby.count; ++n) {
    if (!overlaps(nearby, n, query.box)) {
      ++leftOutByBox;
      continue;
    }
    if (nearby.cloth[n] == query.cloth && nearAtRest(nearby, n, query)) {
      ++leftOutAtRest;
      continue;
    }
    expected.push_back(n);
  }
  out.resize(found);
  EXPECT_EQ(out, expected);
  EXPECT_GT(leftOutAtRest, 20) << "the rest gap must be tested, or the case is too easy";
  EXPECT_GT(leftOutByBox, 20) << "and the box";
  EXPECT_GT(expected.size(), 40u);
}

// Every count from 0 to 40 (whole SIMD blocks and their tails) and every level: the same places.
TEST(NearbyFilter, EveryLevelKeepsTheSameParticles) {
  const SimdLevel widest = detectedSimdLevel();
  for (std::uint32_t count = 0; count <= 40; ++count) {
    NearbyQuery query;
    NearbyParticles nearby = randomNearby(count, 100 + count, query);
    std::vector<std::uint32_t> reference(count + 1), got(count + 1);
    const std::uint32_t expected = filterNearbyScalar(nearby, query, reference.data());
    reference.resize(expected);
    for (SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
      if (setSimdLevel(level) != level) continue;
      for (bool padded : {false, true}) {
        if (padded) nearby.padLanes();
        got.assign(count + 16, 0);
        const std::uint32_t found = filterNearby(nearby, query, got.data());
        got.resize(found);
        EXPECT_EQ(got, reference) << simdLevelName(level) << ", " << count << " particles, padded " << padded;
      }
    }
  }
  setSimdLevel(widest);
}

// The particles that may reach a few triangles together, taken apart from a patch's
// (keepOverlapping): exactly those whose boxes overlap the group's box, in order, on every level;
// and each triangle's filter over them keeps the same particles as over all of the patch's.
TEST(NearbyFilter, AGroupsParticlesAreThoseOverlappingItsBoxAndFilterTheSame) {
  const SimdLevel widest = detectedSimdLevel();
  for (std::uint32_t count : {0u, 5u, 16u, 37u, 300u}) {
    NearbyQuery query;
    NearbyParticles nearby = randomNearby(count, 200 + count, query);
    nearby.padLanes();
    const Aabb group{query.box.min - Vec3{0.05f, 0.05f, 0.05f}, query.box.max + Vec3{0.1f, 0.0f, 0.05f}};
    // Each particle by every field it has: its key and cloth, then its floats.
    const auto fields = [](const NearbyParticles& p, std::uint32_t n) {
      return std::vector<float>{static_cast<float>(p.key[n]),
                                static_cast<float>(p.cloth[n]),
                                p.minX[n],
                                p.minY[n],
                                p.minZ[n],
                                p.maxX[n],
                                p.maxY[n],
                                p.maxZ[n],
                                p.restX[n],
                                p.restY[n],
                                p.restZ[n],
                                p.x[n],
                                p.y[n],
                                p.z[n],
                                p.moveX[n],
                                p.moveY[n],
                                p.moveZ[n],
                                p.thickness[n]};
    };
    std::vector<std::vector<float>> expected;
    for (std::uint32_t n = 0; n < nearby.count; ++n) {
      if (overlaps(nearby, n, group)) expected.push_back(fields(nearby, n));
    }
    std::vector<std::uint32_t> all(count + 16);
    all.resize(filterNearbyScalar(nearby, query, all.data()));
    for (std::uint32_t& place : all) place = nearby.key[place];
    for (SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
      if (setSimdLevel(level) != level) continue;
      NearbyParticles kept;
      kept.reserve(count);
      keepOverlapping(nearby, group, kept);
      std::vector<std::vector<float>> got;
      for (std::uint32_t n = 0; n < kept.count; ++n) got.push_back(fields(kept, n));
      EXPECT_EQ(got, expected) << simdLevelName(level) << ", " << count << " particles";
      EXPECT_EQ(kept.lanesEnd % 16, 0u);
      std::vector<std::uint32_t> filtered(count + 16);
      filtered.resize(filterNearby(kept, query, filtered.data()));
      for (std::uint32_t& place : filtered) place = kept.key[place];
      EXPECT_EQ(filtered, all) << simdLevelName(level) << ", " << count << " particles";
    }
  }
  setSimdLevel(widest);
}

// A group's corners by corner (GroupCorners) from keys three a triangle, followed by a block of
// corners no cloth has: they must not be read as keys.
struct SplitCorners {
  std::vector<std::uint32_t> corner[3];
  std::uint32_t first = 0;
  GroupCorners group() const { return {{corner[0].data(), corner[1].data(), corner[2].data()}, first}; }
};

SplitCorners splitCorners(const std::vector<std::uint32_t>& keys, std::uint32_t first) {
  SplitCorners split;
  split.first = first;
  for (int c = 0; c < 3; ++c) {
    for (std::size_t t = 0; 3 * t < keys.size(); ++t) split.corner[c].push_back(keys[3 * t + c] - first);
    split.corner[c].resize(split.corner[c].size() + 16, 1u << 30);
  }
  return split;
}

// The triangles' side of the filter, made for a group at once (prepareQueries): on every level the
// same bits as one triangle at a time (some coordinates are +0 and -0, whose min and max depend on
// the order of the operands), and what each field says of the triangle's corners.
TEST(NearbyFilter, AGroupsQueriesAreTheSameBitsOnEveryLevelAndHoldTheirCorners) {
  const SimdLevel widest = detectedSimdLevel();
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  constexpr std::uint32_t kKeys = 40;
  std::vector<Vec3> position(kKeys), move(kKeys), rest(kKeys);
  std::vector<float> slack(kKeys);
  const auto coordinate = [&](std::uint32_t k, float scale) {
    return k % 7 == 0 ? 0.0f : k % 7 == 1 ? -0.0f : unit(random) * scale;
  };
  for (std::uint32_t k = 0; k < kKeys; ++k) {
    position[k] = {coordinate(k, 1.0f), unit(random), coordinate(k + 3, 1.0f)};
    move[k] = {coordinate(k + 1, 0.1f), coordinate(k + 2, 0.1f), unit(random) * 0.1f};
    rest[k] = {unit(random), unit(random), unit(random)};
    slack[k] = k % 5 == 0 ? 0.0f : 0.01f + 0.01f * unit(random);  // (no thickness: no slack)
  }
  const CornerArrays corners{position.data(), move.data(), slack.data(), rest.data()};
  const auto bits = [](float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
  };
  for (std::uint32_t count = 1; count <= NearbyQueries::kMost; ++count) {
    std::vector<std::uint32_t> keys(3 * count);
    for (std::uint32_t& key : keys) key = 3 + static_cast<std::uint32_t>(random() % (kKeys - 3));
    const SplitCorners split = splitCorners(keys, 3);
    NearbyQueries reference;
    prepareQueriesScalar(corners, split.group(), count, reference);
    for (std::uint32_t t = 0; t < count; ++t) {
      const NearbyQuery q = reference.query(t);
      const Vec3 x[3] = {position[keys[3 * t]], position[keys[3 * t + 1]], position[keys[3 * t + 2]]};
      const Vec3 m[3] = {move[keys[3 * t]], move[keys[3 * t + 1]], move[keys[3 * t + 2]]};
      for (int c = 0; c < 3; ++c) {
        const float s = slack[keys[3 * t + c]];
        EXPECT_TRUE(q.box.contains(x[c] - Vec3{s, s, s} * 0.999f) &&
                    q.box.contains(x[c] + m[c] + Vec3{s, s, s} * 0.999f));
        EXPECT_TRUE(reference.sweeps.contains(x[c]) && reference.sweeps.contains(x[c] + m[c]));
        EXPECT_TRUE(q.cornerBox.contains(x[c]));
        EXPECT_LE(length(x[c] - q.centre), q.radius);
        EXPECT_EQ(q.rest[c].x, rest[keys[3 * t + c]].x);
        EXPECT_LE(length(m[c] - q.cornerMove), q.spread * 1.0001f + 1e-7f);
      }
      EXPECT_NEAR(q.cornerBox.max.y, std::max({x[0].y, x[1].y, x[2].y}), 0.0f);
    }
    for (SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
      if (setSimdLevel(level) != level) continue;
      NearbyQueries got;
      prepareQueries(corners, split.group(), count, got);
      ASSERT_EQ(got.count, count);
      for (std::uint32_t t = 0; t < count; ++t) {
        const NearbyQuery a = reference.query(t), b = got.query(t);
        const float fa[] = {a.box.min.x,       a.box.min.y,       a.box.min.z,       a.box.max.x,
                            a.box.max.y,       a.box.max.z,       a.cornerBox.min.x, a.cornerBox.min.y,
                            a.cornerBox.min.z, a.cornerBox.max.x, a.cornerBox.max.y, a.cornerBox.max.z,
                            a.rest[0].x,       a.rest[1].y,       a.rest[2].z,       a.cornerMove.x,
                            a.cornerMove.y,    a.cornerMove.z,    a.spread,          a.centre.x,
                            a.centre.y,        a.centre.z,        a.radius};
        const float fb[] = {b.box.min.x,       b.box.min.y,       b.box.min.z,       b.box.max.x,
                            b.box.max.y,       b.box.max.z,       b.cornerBox.min.x, b.cornerBox.min.y,
                            b.cornerBox.min.z, b.cornerBox.max.x, b.cornerBox.max.y, b.cornerBox.max.z,
                            b.rest[0].x,       b.rest[1].y,       b.rest[2].z,       b.cornerMove.x,
                            b.cornerMove.y,    b.cornerMove.z,    b.spread,          b.centre.x,
                            b.centre.y,        b.centre.z,        b.radius};
        for (std::size_t f = 0; f < std::size(fa); ++f) {
          EXPECT_EQ(bits(fa[f]), bits(fb[f]))
              << simdLevelName(level) << ", " << count << " triangles, triangle " << t << ", field " << f;
        }
      }
      const float sa[] = {reference.sweeps.min.x, reference.sweeps.min.z, reference.sweeps.max.x,
                          reference.sweeps.max.z};
      const float sb[] = {got.sweeps.min.x, got.sweeps.min.z, got.sweeps.max.x, got.sweeps.max.z};
      for (std::size_t f = 0; f < std::size(sa); ++f) EXPECT_EQ(bits(sa[f]), bits(sb[f]));
    }
  }
  setSimdLevel(widest);
}

// The pairs within reach of their triangle (keepWithinReach): every level keeps the same, in order;
// none whose path's box misses the corners' box or whose start lies too far from the plane; none is
// turned away that the exact tests after it keep (the plane test, the same operations, and the exact
// start distance to the triangle, which the bounds by the ball round the corners and by the edges'
// planes stay below); and each test turns some away, the bounds some that the others keep.
TEST(NearbyFilter, PairsWithinReachAreThoseTheExactTestsMayKeepOnEveryLevel) {
  const SimdLevel widest = detectedSimdLevel();
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  constexpr std::uint32_t kKeys = 48;
  std::vector<Vec3> position(kKeys), move(kKeys), rest(kKeys);
  std::vector<float> slack(kKeys, 0.01f);
  for (std::uint32_t k = 0; k < kKeys; ++k) {
    position[k] = Vec3{unit(random), unit(random), unit(random)} * 0.3f;
    move[k] = Vec3{unit(random), unit(random), unit(random)} * 0.02f;
  }
  const CornerArrays corners{position.data(), move.data(), slack.data(), rest.data()};
  std::vector<std::uint32_t> keys(3 * NearbyQueries::kMost);
  for (std::uint32_t t = 0; t < NearbyQueries::kMost; ++t) {
    // Triangles of a corner and two round it, one collapsed to a segment.
    keys[3 * t] = t;
    keys[3 * t + 1] = 16 + t;
    keys[3 * t + 2] = t == 5 ? 16 + t : 32 + t;
    // Every other one a right triangle, whose box's fourth corner lies far from it.
    position[16 + t] =
        position[t] + (t % 2 == 0 ? Vec3{0.5f, 0.0f, 0.0f} : Vec3{unit(random), unit(random), unit(random)} * 0.3f);
    position[32 + t] =
        position[t] + (t % 2 == 0 ? Vec3{0.5f, 0.5f, 0.0f} : Vec3{unit(random), unit(random), unit(random)} * 0.3f);
  }
  NearbyQueries queries;
  queries.thickness = 0.02f;
  queries.slackOfTravel = 0.1f;
  queries.slackOfThickness = 0.625f;
  prepareQueriesScalar(corners, splitCorners(keys, 0).group(), NearbyQueries::kMost, queries);
  NearbyQuery unused;
  const NearbyParticles nearby = randomNearby(300, 12, unused);
  NearbyPairs all;
  all.reserve(300 * NearbyQueries::kMost);
  for (std::uint32_t n = 0; n < nearby.count; ++n) {
    for (std::uint32_t t = 0; t < NearbyQueries::kMost; ++t) {
      all.place[all.count] = n;
      all.triangle[all.count++] = t;
    }
  }
  NearbyPairs reference = all;
  keepWithinReachScalar(nearby, queries, reference);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> kept;
  for (std::uint32_t i = 0; i < reference.count; ++i) kept.emplace_back(reference.place[i], reference.triangle[i]);
  int keptByExact = 0, leftOutByPath = 0, leftOutByPlane = 0, leftOutByEdges = 0;
  for (std::uint32_t i = 0; i < all.count; ++i) {
    const std::uint32_t n = all.place[i], t = all.triangle[i];
    const NearbyQuery query = queries.query(t);
    const Vec3 x{nearby.x[n], nearby.y[n], nearby.z[n]};
    const Vec3 a = position[keys[3 * t]], b = position[keys[3 * t + 1]], c = position[keys[3 * t + 2]];
    const Vec3 rel = Vec3{nearby.moveX[n], nearby.moveY[n], nearby.moveZ[n]} -
                     Vec3{queries.moveX[t], queries.moveY[t], queries.moveZ[t]};
    const float thickness = std::max(nearby.thickness[n], queries.thickness);
    const float within = thickness + queries.spread[t] + 0.1f * length(rel) + 0.625f * thickness;
    const Vec3 unitNormal = normalize(cross(b - a, c - a));
    const bool byPlane = !(std::fabs(dot(x - a, unitNormal)) > within + std::fabs(dot(rel, unitNormal)));
    const bool byDistance = !(length(closestOnTriangle(a, b, c, x).point - x) > within + length(rel));
    const bool isKept = std::find(kept.begin(), kept.end(), std::make_pair(n, t)) != kept.end();
    if (!pathMeets(nearby, n, query)) {
      ++leftOutByPath;
      EXPECT_FALSE(isKept) << "particle " << n << ", triangle " << t;
    } else if (!byPlane) {
      ++leftOutByPlane;
      EXPECT_FALSE(isKept) << "particle " << n << ", triangle " << t;
    } else if (byDistance) {
      ++keptByExact;
      EXPECT_TRUE(isKept) << "particle " << n << ", triangle " << t;
    } else if (!isKept) {
      ++leftOutByEdges;
    }
  }
  EXPECT_GT(keptByExact, 50);
  EXPECT_GT(leftOutByPath, 200) << "the path must be tested, or the case is too easy";
  EXPECT_GT(leftOutByPlane, 20) << "and the plane";
  EXPECT_GT(leftOutByEdges, 20) << "and the edges";
  for (SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
    if (setSimdLevel(level) != level) continue;
    for (std::uint32_t count : {0u, 1u, 15u, 16u, 17u, 100u, all.count}) {
      NearbyPairs got = all, expected = all;
      got.count = expected.count = count;
      keepWithinReachScalar(nearby, queries, expected);
      keepWithinReach(nearby, queries, got);
      ASSERT_EQ(got.count, expected.count) << simdLevelName(level) << ", " << count << " pairs";
      for (std::uint32_t i = 0; i < got.count; ++i) {
        EXPECT_EQ(got.place[i], expected.place[i]);
        EXPECT_EQ(got.triangle[i], expected.triangle[i]);
      }
    }
  }
  setSimdLevel(widest);
}

}  // namespace
}  // namespace drape
