// Sweeps on interleaved particles (src/interleaved_simd.h) must give exactly the bytes of sweeps on
// the separate position arrays, for every link law, SIMD level, tile size and thread count, and the
// mesh builder must pick them for irregular meshes only. A white-box test: it switches the layout of
// a cloth, which the library otherwise picks from its topology.

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "cloth.h"
#include "distance_solver.h"
#include "drape/simd.h"
#include "interleaved_simd.h"
#include "mesh_shapes.h"
#include "mesh_topology.h"
#include "thread_pool.h"

namespace drape {
namespace {

// An irregular disc of `rings` rings pinned at its rim, every family on, with compliant shear links
// and a softer bend family when asked, so that all three link laws run.
MeshClothDef discDef(bool compliant, int rings = 40) {
  MeshClothDef def = mesh_shapes::discMesh(rings, 1.0f, 2.0f);
  def.pinned = mesh_shapes::discRim(rings);
  if (compliant) {
    def.shear.compliance = 1e-6f;
    def.bend.stiffness = 0.7f;
  }
  return def;
}

struct Sweeps {
  bool interleaved = false;
  bool sqrtApproximation = false;
  std::uint32_t tileParticles = 0;  // 0: the library's choice
  int threads = 1;
};

// Positions and multipliers after 6 sweeps from a jittered start (every link violated). The
// multipliers are in constraint order, which follows the tiles: only with the library's tiles.
std::vector<float> sweptState(const MeshClothDef& def, const Sweeps& how) {
  Cloth cloth = makeCloth(def);
  if (how.tileParticles > 0)
    cloth.topology = std::make_shared<const ClothTopology>(buildMeshCloth(def, how.tileParticles).topology);
  setInterleavedSweep(cloth, how.interleaved);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> jitter(-0.004f, 0.004f);
  ParticleArrays& p = cloth.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.inverseMass[k] == 0.0f) continue;
    p.x[k] += jitter(random);
    p.y[k] += jitter(random) - 0.003f;  // and down, so that the tethers pull too
    p.z[k] += jitter(random);
  }
  ThreadPool pool(how.threads);
  resetMultipliers(cloth);
  for (int sweep = 0; sweep < 6; ++sweep) solveClothConstraints(cloth, 1.0f / 60.0f, how.sqrtApproximation, pool);
  std::vector<float> state(p.x.data(), p.x.data() + p.size());
  state.insert(state.end(), p.y.data(), p.y.data() + p.size());
  state.insert(state.end(), p.z.data(), p.z.data() + p.size());
  if (how.tileParticles == 0) state.insert(state.end(), cloth.lambda.data(), cloth.lambda.data() + cloth.lambda.size());
  return state;
}

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(InterleavedSweep, GivesTheBytesOfTheSeparateArraysForEveryLawLevelAndTileSize) {
  const SimdLevel detected = detectedSimdLevel();
  for (const bool compliant : {false, true}) {
    for (const bool sqrtApproximation : {false, true}) {
      const MeshClothDef def = discDef(compliant);
      setSimdLevel(SimdLevel::Scalar);
      const std::vector<float> reference = sweptState(def, {false, sqrtApproximation, 0, 1});
      for (int level = 0; level <= static_cast<int>(detected); ++level) {
        setSimdLevel(static_cast<SimdLevel>(level));
        for (const std::uint32_t tileParticles : {0u, 300u}) {
          SCOPED_TRACE(testing::Message()
                       << "compliant " << compliant << ", sqrt " << sqrtApproximation << ", "
                       << simdLevelName(static_cast<SimdLevel>(level)) << ", tiles of " << tileParticles);
          std::vector<float> positions = reference;
          if (tileParticles > 0) positions.resize(3 * makeCloth(def).particles.size());
          EXPECT_TRUE(sameBytes(sweptState(def, {true, sqrtApproximation, tileParticles, 1}), positions));
        }
      }
    }
  }
  setSimdLevel(detected);
}

TEST(InterleavedSweep, GivesTheSameBytesSplitBetweenThreads) {
  // 37,297 particles: enough to be split between three threads (kMinParticlesPerThread).
  const MeshClothDef def = discDef(true, 111);
  const SimdLevel detected = detectedSimdLevel();
  setSimdLevel(SimdLevel::Scalar);
  const std::vector<float> reference = sweptState(def, {false, false, 0, 1});
  for (int level = 0; level <= static_cast<int>(detected); ++level) {
    setSimdLevel(static_cast<SimdLevel>(level));
    for (const int threads : {2, 3}) {
      SCOPED_TRACE(testing::Message() << simdLevelName(static_cast<SimdLevel>(level)) << ", " << threads << " threads");
      EXPECT_TRUE(sameBytes(sweptState(def, {true, false, 0, threads}), reference));
    }
  }
  setSimdLevel(detected);
}

TEST(InterleavedSweep, TheKernelMatchesTheScalarKernelOnEveryRangeLength) {
  // Ranges of 0 to 70 links (whole vectors of 8, 16 and 32, and every tail) of one batch.
  Cloth cloth = makeCloth(discDef(false));
  setInterleavedSweep(cloth, true);
  ParticleArrays& p = cloth.particles;
  for (std::size_t k = 0; k < p.size(); ++k) p.y[k] -= 0.001f * static_cast<float>(k % 5);
  const ClothTopology& t = *cloth.topology;
  const LinkArrays links{p.x.data(),
                         p.y.data(),
                         p.z.data(),
                         p.inverseMass.data(),
                         t.first.data(),
                         t.second.data(),
                         nullptr,
                         t.restLength.data(),
                         0.0f,
                         1.0f,
                         0.0f};
  const std::uint32_t begin = t.batches[0].begin + 5;  // not a multiple of any vector width
  const SimdLevel detected = detectedSimdLevel();
  for (std::uint32_t count = 0; count <= 70; ++count) {
    ASSERT_LE(begin + count, t.batches[0].end);
    std::vector<float> results[3];
    for (int level = 0; level <= static_cast<int>(detected); ++level) {
      setSimdLevel(static_cast<SimdLevel>(level));
      interleaveParticles(p, cloth.interleaved.data(), 0, static_cast<std::uint32_t>(p.size()));
      const float largest =
          projectInterleavedLinks(links, cloth.interleaved.data(), LinkLaw::Rigid, begin, begin + count);
      results[level].assign(cloth.interleaved.data(), cloth.interleaved.data() + cloth.interleaved.size());
      results[level].push_back(largest);
      if (level > 0) {
        EXPECT_TRUE(sameBytes(results[level], results[0])) << count << " links, level " << level;
      }
    }
  }
  setSimdLevel(detected);
}

TEST(InterleavedSweep, IsChosenForIrregularMeshesAndNotForGridsOrGridMeshes) {
  EXPECT_TRUE(makeCloth(discDef(false)).topology->interleavedSweep);
  EXPECT_FALSE(makeCloth(mesh_shapes::gridMesh(64, 2.0f, 2.0f)).topology->interleavedSweep);
  ClothDef grid;
  grid.resolutionU = grid.resolutionV = 32;
  EXPECT_FALSE(makeCloth(grid).topology->interleavedSweep);
  EXPECT_EQ(makeCloth(discDef(false)).interleaved.size(), 4 * makeCloth(discDef(false)).particles.size());
}

}  // namespace
}  // namespace drape
