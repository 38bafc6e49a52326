// Dihedral bending (src/dihedral_bend.h): the gradients of the hinge angle against finite
// differences, and the sweep with hinges giving the same bytes on either particle layout, at every
// SIMD level and thread count. The physics (a compliant hinge's deflection, no resistance in the
// plane) is in tests/mesh_cloth_test.cpp.

#include "dihedral_bend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "cloth.h"
#include "distance_solver.h"
#include "drape/simd.h"
#include "mesh_shapes.h"
#include "thread_pool.h"

namespace drape {
namespace {

float& component(Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
float component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

TEST(DihedralBend, GradientsAreThoseOfTheAngleAndAddUpToZero) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  for (int trial = 0; trial < 50; ++trial) {
    // A hinge about the z axis, wings to either side, every corner moved at random.
    Vec3 corners[4] = {{0, 0, 0}, {0, 0, 1}, {-1, 0, 0.5f}, {1, 0, 0.5f}};
    for (Vec3& c : corners) c += Vec3{jitter(random), jitter(random), jitter(random)};
    const HingeGradients g = hingeGradients(corners[0], corners[1], corners[2], corners[3]);
    ASSERT_TRUE(g.valid);
    EXPECT_NEAR(g.angle, hingeAngle(corners[0], corners[1], corners[2], corners[3]), 1e-5);
    const Vec3 gradient[4] = {g.a, g.b, g.c, g.d};
    const Vec3 sum = g.a + g.b + g.c + g.d;
    EXPECT_LT(length(sum), 1e-4f * length(g.c));  // moving the hinge whole turns nothing
    for (int k = 0; k < 4; ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        // Central differences of the angle in double: error ~h^2, far below the tolerance.
        constexpr float h = 1e-3f;
        Vec3 plus[4] = {corners[0], corners[1], corners[2], corners[3]};
        Vec3 minus[4] = {corners[0], corners[1], corners[2], corners[3]};
        component(plus[k], axis) += h;
        component(minus[k], axis) -= h;
        const double numeric =
            (hingeAngle(plus[0], plus[1], plus[2], plus[3]) - hingeAngle(minus[0], minus[1], minus[2], minus[3])) /
            (2.0 * h);
        EXPECT_NEAR(component(gradient[k], axis), numeric, 2e-3 * (1.0 + std::fabs(numeric)))
            << "corner " << k << ", axis " << axis << ", trial " << trial;
      }
    }
  }
}

TEST(DihedralBend, AFlatHingeHasAngleZeroAndFoldingUpAndDownHaveOppositeSigns) {
  EXPECT_EQ(hingeAngle({0, 0, 0}, {0, 0, 1}, {-1, 0, 0.5f}, {1, 0, 0.5f}), 0.0);
  const double up = hingeAngle({0, 0, 0}, {0, 0, 1}, {-1, 0, 0.5f}, {1, 0.5f, 0.5f});
  const double down = hingeAngle({0, 0, 0}, {0, 0, 1}, {-1, 0, 0.5f}, {1, -0.5f, 0.5f});
  EXPECT_NEAR(std::fabs(up), std::atan(0.5), 1e-6);
  EXPECT_NEAR(up, -down, 1e-12);
  EXPECT_FALSE(hingeGradients({0, 0, 0}, {0, 0, 1}, {0, 0, 0.5f}, {1, 0, 0.5f}).valid);  // a sliver
}

// The positions after 6 sweeps of a jittered disc with compliant dihedral bending.
std::vector<float> sweptDisc(bool interleaved, int threads) {
  MeshClothDef def = mesh_shapes::discMesh(111, 1.0f, 2.0f);  // 37,297 particles: splits on 3 threads
  def.pinned = mesh_shapes::discRim(111);
  def.bendModel = BendModel::Dihedral;
  def.bend.compliance = 1e-3f;
  Cloth cloth = makeCloth(def);
  setInterleavedSweep(cloth, interleaved);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> jitter(-0.004f, 0.004f);
  ParticleArrays& p = cloth.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.inverseMass[k] == 0.0f) continue;
    p.x[k] += jitter(random);
    p.y[k] += jitter(random) - 0.003f;
    p.z[k] += jitter(random);
  }
  ThreadPool pool(threads);
  resetMultipliers(cloth);
  for (int sweep = 0; sweep < 6; ++sweep) solveClothConstraints(cloth, 1.0f / 60.0f, false, pool);
  std::vector<float> state(p.y.data(), p.y.data() + p.size());
  state.insert(state.end(), cloth.lambda.data(), cloth.lambda.data() + cloth.lambda.size());
  return state;
}

TEST(DihedralBend, HingesGiveTheSameBytesOnEitherLayoutEveryLevelAndThreadCount) {
  const SimdLevel detected = detectedSimdLevel();
  setSimdLevel(SimdLevel::Scalar);
  const std::vector<float> reference = sweptDisc(false, 1);
  for (int level = 0; level <= static_cast<int>(detected); ++level) {
    setSimdLevel(static_cast<SimdLevel>(level));
    for (const int threads : {1, 3}) {
      SCOPED_TRACE(testing::Message() << simdLevelName(static_cast<SimdLevel>(level)) << ", " << threads << " threads");
      const std::vector<float> state = sweptDisc(true, threads);
      ASSERT_EQ(state.size(), reference.size());
      EXPECT_EQ(std::memcmp(state.data(), reference.data(), state.size() * sizeof(float)), 0);
    }
  }
  setSimdLevel(detected);
}

}  // namespace
}  // namespace drape
