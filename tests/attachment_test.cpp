// Moving attachments: pins that follow a frame or a collider, with their tethers; a cloth carried
// by a moving rail keeps its links' lengths; a flag on a turning pole turns with it; letting go
// releases the particles with the frame's velocity.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "test_support.h"

namespace drape {
namespace {

std::vector<int> topRow(int resolution) {
  std::vector<int> row;
  for (int i = 0; i < resolution; ++i) row.push_back(i);
  return row;
}

// Largest relative stretch of the structural links of a square grid cloth.
float largestStretch(const ClothView& view, int n, float spacing) {
  float largest = 0.0f;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec3 p = test::particle(view, static_cast<std::size_t>(j * n + i));
      if (i + 1 < n) largest = std::fmax(largest, length(test::particle(view, j * n + i + 1) - p) / spacing - 1.0f);
      if (j + 1 < n) largest = std::fmax(largest, length(test::particle(view, (j + 1) * n + i) - p) / spacing - 1.0f);
    }
  }
  return largest;
}

// A curtain on a rail that speeds up sideways to 1 m/s: its pins are exactly where the rail took
// them every step, and its tethers, following the pins, keep its links within 2.5 % of their length
// at the seed scenes' 4 substeps of 2 sweeps (measured: 1.9 % at the rows under the pins while the
// rail accelerates at 2 m/s^2, against 3.8 % when the same pins are moved once a step by
// setParticle; 5.4 % at 1 x 10, where both are the same: a tether bounds the distance to its pin,
// not the sideways lag that few sweeps leave; docs/physics.md, "Moving attachments").
TEST(Attachments, ACurtainOnAMovingRailFollowsItAndKeepsItsLength) {
  const int n = 32;
  World world(test::makeWorldDef(2, 4));
  const ClothId cloth = world.addCloth(test::makeCurtain(n, 1.0f, 2.0f, PinPattern::FirstRow));
  const std::vector<int> row = topRow(n);
  const AttachmentId rail = world.attach(cloth, row, Transform{});
  const std::vector<float> startX(world.cloth(cloth).x.begin(), world.cloth(cloth).x.begin() + n);
  // The same curtain hanging still: the stretch its weight gives at these sweeps.
  World still(test::makeWorldDef(2, 4));
  const ClothId stillCloth = still.addCloth(test::makeCurtain(n, 1.0f, 2.0f, PinPattern::FirstRow));
  float stillStretch = 0.0f;
  for (int step = 1; step <= 120; ++step) {
    still.step();
    stillStretch =
        std::fmax(stillStretch, largestStretch(still.cloth(stillCloth), n, 1.0f / static_cast<float>(n - 1)));
  }
  float movingStretch = 0.0f;
  for (int step = 1; step <= 120; ++step) {
    // Speeds up to 1 m/s over the first half second, then holds it.
    const float t = static_cast<float>(step) / 60.0f;
    const float x = t < 0.5f ? t * t : t - 0.25f;
    world.moveAttachment(rail, {{x, 0.0f, 0.0f}, {}});
    world.step();
    const ClothView view = world.cloth(cloth);
    for (int i = 0; i < n; ++i) ASSERT_NEAR(view.x[i], startX[i] + x, 1e-5f) << "step " << step;
    movingStretch = std::fmax(movingStretch, largestStretch(view, n, 1.0f / static_cast<float>(n - 1)));
  }
  EXPECT_LT(movingStretch, stillStretch + 0.025f);
  EXPECT_NEAR(world.attachmentTransform(rail).position.x, 2.0f - 0.25f, 1e-4f);
}

// A flag attached along its pole side to a pole (a capsule collider) turning at 1 rad/s about the
// vertical: its attached particles turn with it, exactly, and the flag stays out of the pole.
TEST(Attachments, AFlagOnATurningPoleTurnsWithIt) {
  const int n = 16;
  World world(test::makeWorldDef(10, 2));
  ColliderDef pole;
  pole.shape = CapsuleShape{0.02f, 1.0f};
  pole.transform.position = {0.0f, 1.0f, 0.0f};
  pole.angularVelocity = {0.0f, 1.0f, 0.0f};
  const ColliderId id = world.addCollider(pole);
  ClothDef flag = test::makeCurtain(n, 0.6f, 1.8f, PinPattern::None);
  flag.origin = {0.03f, 1.8f, 0.0f};
  std::vector<int> side;
  for (int j = 0; j < n; ++j) {
    side.push_back(j * n);
    flag.pinned.push_back({0, j});
  }
  const ClothId cloth = world.addCloth(flag);
  world.attach(cloth, side, id);
  std::vector<Vec3> start;
  for (int k : side) start.push_back(test::particle(world.cloth(cloth), static_cast<std::size_t>(k)));
  for (int step = 1; step <= 90; ++step) {
    world.step();
    const Quat turn = axisAngle({0, 1, 0}, static_cast<float>(step) / 60.0f);
    const ClothView view = world.cloth(cloth);
    for (std::size_t i = 0; i < side.size(); ++i) {
      const Vec3 expected = rotate(turn, start[i] - pole.transform.position) + pole.transform.position;
      ASSERT_LT(length(test::particle(view, static_cast<std::size_t>(side[i])) - expected), 1e-4f) << "step " << step;
    }
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      const Vec3 p = test::particle(view, k);
      ASSERT_GE(std::hypot(p.x, p.z), 0.02f + flag.thickness - 1e-4f) << "step " << step;
    }
  }
}

// A cape attached to a capsule (a character) walking forward is carried along: after 2 s at
// 0.8 m/s the cape has moved with it, and nothing of it is inside the capsule.
TEST(Attachments, ACapeOnAMovingCapsuleIsCarriedAlongOutsideIt) {
  World world(test::makeWorldDef(10, 2));
  ColliderDef body;
  body.shape = CapsuleShape{0.2f, 0.5f};
  body.transform.position = {0.0f, 1.0f, 0.0f};
  body.linearVelocity = {0.0f, 0.0f, 0.8f};
  const ColliderId id = world.addCollider(body);
  // A cape hanging behind the body (at z = -0.21), its top row at shoulder height.
  ClothDef cape = test::makeCurtain(16, 0.5f, 1.5f, PinPattern::FirstRow, -0.22f);
  const ClothId cloth = world.addCloth(cape);
  world.attach(cloth, topRow(16), id);
  for (int step = 0; step < 120; ++step) {
    world.step();
    const Vec3 centre = world.collider(id).transform.position;
    const ClothView view = world.cloth(cloth);
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      const Vec3 p = test::particle(view, k) - centre;
      const float along = std::fmax(-0.5f, std::fmin(p.y, 0.5f));
      ASSERT_GE(length(p - Vec3{0.0f, along, 0.0f}), 0.2f + cape.thickness - 2e-3f) << "step " << step;
    }
  }
  const ClothView view = world.cloth(cloth);
  float meanZ = 0.0f;
  for (float z : view.z) meanZ += z / static_cast<float>(view.z.size());
  EXPECT_NEAR(meanZ, 1.6f - 0.22f, 0.1f);
}

// Letting go: a sheet carried upwards at 2 m/s and released leaves with that velocity (momentum),
// then falls.
TEST(Attachments, DetachedParticlesLeaveWithTheFramesVelocity) {
  World world(test::makeWorldDef(10, 1));
  const ClothId cloth = world.addCloth(test::makeSheet(8, 0.5f, 1.0f, PinPattern::None));
  std::vector<int> all(64);
  for (int k = 0; k < 64; ++k) all[k] = k;
  const AttachmentId hand = world.attach(cloth, all, Transform{});
  world.moveAttachment(hand, {{0.0f, 2.0f / 60.0f, 0.0f}, {}});
  for (int step = 0; step < 30; ++step) world.step();
  world.detach(hand);
  const ClothView view = world.cloth(cloth);
  for (std::size_t k = 0; k < 64; ++k) EXPECT_NEAR(test::particleVelocity(world, view, k).y, 2.0f, 1e-3f);
  world.step();
  EXPECT_NEAR(test::particleVelocity(world, world.cloth(cloth), 0).y, 2.0f - 9.81f / 60.0f, 1e-2f);
}

}  // namespace
}  // namespace drape
