// The bounded soak of issue 10: each seed scene stepped 100,000 times (28 simulated minutes) stays
// finite, its cloths stay where their pins hold them (no particle further from the nearest pin of
// its cloth than the cloth's diagonal), and its energy stays bounded: once every shot has been fired
// and has landed, nothing feeds the scene, so its mechanical energy may not rise above what it was
// then. scripts/soak.sh runs the long version (DRAPE_SOAK_STEPS=1000000) and reports the step time.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

constexpr int kCheckEvery = 10000;

// 100,000 steps, or DRAPE_SOAK_STEPS.
int soakSteps() {
  const char* steps = std::getenv("DRAPE_SOAK_STEPS");
  return steps != nullptr ? std::atoi(steps) : 100000;
}

// Kinetic plus potential energy (above y = 0) of every free particle and live sphere, joules.
double mechanicalEnergy(const drape::World& world, float gravity) {
  const double h = world.substepSeconds();
  double energy = 0.0;
  for (int c = 0; c < world.clothCount(); ++c) {
    const drape::ClothView view = world.cloth(world.clothId(c));
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      if (view.inverseMass[k] == 0.0f) continue;
      const double mass = 1.0 / view.inverseMass[k];
      const double vx = (view.x[k] - view.previousX[k]) / h, vy = (view.y[k] - view.previousY[k]) / h,
                   vz = (view.z[k] - view.previousZ[k]) / h;
      energy += 0.5 * mass * (vx * vx + vy * vy + vz * vz) + mass * gravity * view.y[k];
    }
  }
  drape::SphereId live[64];
  const int count = world.liveSpheres(live);
  for (int k = 0; k < count; ++k) {
    const drape::SphereState s = world.sphere(live[k]);
    energy += 0.5 * s.mass * drape::lengthSquared(s.velocity) + s.mass * gravity * s.position.y;
  }
  return energy;
}

class Soak : public testing::TestWithParam<const char*> {};

TEST_P(Soak, StaysFiniteHeldByThePinsAndWithinItsEnergy) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + GetParam());
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*loaded.scene);
  const float gravity = -built.world.def().gravity.y;
  double settled = 0.0;  // the energy at the first check: every shot of both scenes lands before it
  const int steps = soakSteps();
  for (int step = 1; step <= steps; ++step) {
    const drape::StepResult result = built.world.step();
    ASSERT_EQ(result.flags & drape::kStepNonFinite, 0u) << "step " << step;
    if (step % kCheckEvery != 0) continue;
    const double energy = mechanicalEnergy(built.world, gravity);
    if (step == kCheckEvery) settled = energy;
    // 1 mJ of slack: the speeds read back are rounded to a position's rounding step per substep.
    ASSERT_LE(energy, settled + 1e-3) << GetParam() << " step " << step;
    for (std::size_t c = 0; c < built.cloths.size(); ++c) {
      const drape::ClothDef& def = loaded.scene->cloths[c].cloth;
      const float diagonal = std::hypot(def.sizeU, def.sizeV);
      const drape::ClothView view = built.world.cloth(built.cloths[c]);
      for (std::size_t k = 0; k < view.x.size(); ++k) {
        float nearest = INFINITY;
        for (const drape::GridIndex& pin : def.pinned) {
          const std::size_t p = static_cast<std::size_t>(pin.j * def.resolutionU + pin.i);
          nearest = std::min(nearest, std::hypot(view.x[k] - view.x[p], view.y[k] - view.y[p], view.z[k] - view.z[p]));
        }
        ASSERT_LE(nearest, diagonal) << GetParam() << " cloth " << c << " particle " << k << " step " << step;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, Soak, testing::Values("hanging.json", "net.json"));

}  // namespace
