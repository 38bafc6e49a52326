// Cloths attached to colliders in scene files ("attach_to"): the field names a collider, the cloth's
// pins are attached to it when the world is built and follow its scripted motion in stepScene, and
// every mistake is refused naming the field.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

using drape_scene::parseScene;
using drape_scene::SceneResult;
using nlohmann::json;

constexpr const char* kFile = "test.json";

/// A curtain pinned along its top row under a swinging rail (a capsule along x), attached to it.
json railScene() {
  return json::parse(R"({"timestep": 0.016666666666666666, "substeps": 4, "iterations": 4,
      "cloths": [{"name": "curtain", "origin": [-0.5, 2, 0], "size": [1, 1], "resolution": [10, 10],
                  "pinned": "first-row", "attach_to": "rail"}],
      "colliders": [{"name": "pole", "shape": "sphere", "radius": 0.1, "position": [3, 1, 0]},
                    {"name": "rail", "shape": "capsule", "radius": 0.02, "half_height": 0.7,
                     "position": [0, 2.03, 0], "rotation": {"axis": [0, 0, 1], "degrees": 90},
                     "oscillation": {"amplitude": [0.4, 0, 0.3], "period": 1.5}}]})");
}

SceneResult parse(const json& scene) { return parseScene(scene.dump(), kFile); }

/// Passes when the scene fails with "test.json: <fieldPath>: ..." containing the words.
::testing::AssertionResult failsAt(const json& scene, const std::string& fieldPath, const std::string& words) {
  const SceneResult result = parse(scene);
  if (result.ok()) return ::testing::AssertionFailure() << "the scene was accepted: " << scene.dump();
  const std::string prefix = std::string(kFile) + ": " + fieldPath + ": ";
  if (result.error.rfind(prefix, 0) != 0 || result.error.find(words) == std::string::npos)
    return ::testing::AssertionFailure() << "message \"" << result.error << "\" is not \"" << prefix << "..." << words
                                         << "...\"";
  return ::testing::AssertionSuccess();
}

json withAttachTo(const json& value) {
  json scene = railScene();
  scene["cloths"][0]["attach_to"] = value;
  return scene;
}

TEST(SceneAttachments, AttachToNamesTheColliderByItsIndexInTheScene) {
  const SceneResult result = parse(railScene());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.scene->cloths[0].attachedTo, 1);
  json free = railScene();
  free["cloths"][0].erase("attach_to");
  const SceneResult unattached = parse(free);
  ASSERT_TRUE(unattached.ok()) << unattached.error;
  EXPECT_EQ(unattached.scene->cloths[0].attachedTo, -1);
}

TEST(SceneAttachments, EveryMistakeNamesTheField) {
  EXPECT_TRUE(failsAt(withAttachTo(3), "cloths[0].attach_to", "expected the name of a collider of the scene, got 3"));
  EXPECT_TRUE(failsAt(withAttachTo("rial"), "cloths[0].attach_to", "expected the name of a collider of the scene"));
  EXPECT_TRUE(failsAt(withAttachTo(""), "cloths[0].attach_to", "expected the name of a collider of the scene"));
  // A cloth's own name is not a collider's.
  EXPECT_TRUE(failsAt(withAttachTo("curtain"), "cloths[0].attach_to", "expected the name of a collider"));
  json unpinned = railScene();
  unpinned["cloths"][0]["pinned"] = "none";
  EXPECT_TRUE(failsAt(unpinned, "cloths[0].attach_to", "expected pinned particles to attach"));
  json noColliders = railScene();
  noColliders.erase("colliders");
  EXPECT_TRUE(failsAt(noColliders, "cloths[0].attach_to", "expected the name of a collider"));
}

// The pinned top row is held where it was in the rail's frame, so after every step it is where the
// rail's scripted swing took it, and the rest of the curtain hangs within its length of them (the
// tethers follow).
TEST(SceneAttachments, AttachedPinsFollowTheCollidersScriptedMotion) {
  const SceneResult result = parse(railScene());
  ASSERT_TRUE(result.ok()) << result.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  const drape::ClothView start = built.world.cloth(built.cloths[0]);
  const drape::Vec3 railStart = built.world.collider(built.colliders[1]).transform.position;
  std::vector<drape::Vec3> offsets;
  for (int i = 0; i < 10; ++i) offsets.push_back(drape::Vec3{start.x[i], start.y[i], start.z[i]} - railStart);
  float farthest = 0.0f;
  for (int step = 1; step <= 135; ++step) {  // a period and a half
    drape_scene::stepScene(built);
    const drape::Vec3 rail = built.world.collider(built.colliders[1]).transform.position;
    farthest = std::max(farthest, drape::length(rail - railStart));
    const drape::ClothView view = built.world.cloth(built.cloths[0]);
    for (int i = 0; i < 10; ++i) {
      const drape::Vec3 expected = rail + offsets[i];
      ASSERT_NEAR(view.x[i], expected.x, 1e-4f) << "step " << step << ", particle " << i;
      ASSERT_NEAR(view.y[i], expected.y, 1e-4f) << "step " << step << ", particle " << i;
      ASSERT_NEAR(view.z[i], expected.z, 1e-4f) << "step " << step << ", particle " << i;
    }
    // The tethers follow the pins: the bottom row is no farther from the top than the curtain is long.
    const drape::Vec3 top{view.x[5], view.y[5], view.z[5]};
    const drape::Vec3 bottom{view.x[95], view.y[95], view.z[95]};
    ASSERT_LT(drape::length(bottom - top), 1.0f * 1.02f) << "step " << step;
    ASSERT_LT(bottom.y, rail.y) << "step " << step;
  }
  EXPECT_GT(farthest, 0.45f) << "the rail swung";
}

// The shipped scenes with attachments: a cape on a walking character, a flag on a moving pole. Their
// pins stay where they are on the collider, which does move, and the runs stay finite.
TEST(SceneAttachments, TheShippedAttachedClothsFollowTheirColliders) {
  for (const char* name : {"cape_capsule.json", "flag_pole.json"}) {
    const SceneResult result = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name);
    ASSERT_TRUE(result.ok()) << result.error;
    const drape_scene::Scene& scene = *result.scene;
    ASSERT_EQ(scene.cloths.size(), 1u) << name;
    const int carrier = scene.cloths[0].attachedTo;
    ASSERT_GE(carrier, 0) << name;
    ASSERT_TRUE(scene.colliders[static_cast<std::size_t>(carrier)].oscillation.has_value()) << name;
    drape_scene::SceneWorld built = drape_scene::buildWorld(scene);
    const drape::ColliderId collider = built.colliders[static_cast<std::size_t>(carrier)];
    const drape::Vec3 start = built.world.collider(collider).transform.position;
    const auto pinOffset = [&] {
      const drape::ClothView view = built.world.cloth(built.cloths[0]);
      const drape::Vec3 origin = built.world.collider(collider).transform.position;
      for (std::size_t k = 0; k < view.inverseMass.size(); ++k)
        if (view.inverseMass[k] == 0.0f) return drape::Vec3{view.x[k], view.y[k], view.z[k]} - origin;
      return drape::Vec3{};
    };
    const drape::Vec3 before = pinOffset();
    for (int step = 0; step < 45; ++step) {  // 0.75 s: neither scene's swing is back at its start
      const drape::StepResult stepped = drape_scene::stepScene(built);
      ASSERT_EQ(stepped.flags & drape::kStepNonFinite, 0u) << name << ", step " << step;
    }
    EXPECT_GT(drape::length(built.world.collider(collider).transform.position - start), 0.1f) << name << " moved";
    EXPECT_NEAR(drape::length(pinOffset() - before), 0.0f, 1e-4f) << name << ": the pins stay where they are on it";
  }
}

}  // namespace
