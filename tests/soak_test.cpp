// The bounded soak of issue 10: each seed scene stepped 100,000 times (28 simulated minutes) stays
// finite, and its cloths stay where their pins hold them: no particle further from the nearest pin
// of its cloth than the cloth's diagonal. scripts/soak.sh runs the long version and reports the
// step time.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

constexpr int kSteps = 100000;
constexpr int kCheckEvery = 10000;

class Soak : public testing::TestWithParam<const char*> {};

TEST_P(Soak, AHundredThousandStepsStayFiniteAndHeldByThePins) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + GetParam());
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*loaded.scene);
  for (int step = 1; step <= kSteps; ++step) {
    const drape::StepResult result = built.world.step();
    ASSERT_EQ(result.flags & drape::kStepNonFinite, 0u) << "step " << step;
    if (step % kCheckEvery != 0) continue;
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
