// Robustness of scene loading and stepping against arbitrary input: thousands of random mutations of
// the seed scenes (wrong types, extreme, negative, non-finite and missing values, deleted and
// duplicated entries, truncated text). Each must either load, and then step without crashing and
// without a silent NaN, or be rejected with one message naming the file. Fixed seed: reproducible.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "drape/world.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "temporary_directory.h"

namespace {

using nlohmann::json;

const json kReplacements[] = {
    json(nullptr), json(true),     json(-1),  json(0),         json(1e39),
    json(-1e39),   json(1e-40),    json(3),   json(4097),      json("x"),
    json::array(), json::object(), json({1}), json({0, 0, 0}), json({1e30, 1, 1}),
    json({-5, 2}), json(2.5),      json(1e9), json("corners"),
};

/// Every value in the document, as JSON pointers.
void collectPointers(const json& value, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (value.is_object()) {
    for (const auto& item : value.items()) collectPointers(item.value(), at / item.key(), out);
  } else if (value.is_array()) {
    for (std::size_t k = 0; k < value.size(); ++k) collectPointers(value[k], at / k, out);
  }
}

/// One random change: replace a value, delete an entry, or duplicate an array element.
json mutate(json scene, std::mt19937& random) {
  std::vector<json::json_pointer> pointers;
  collectPointers(scene, json::json_pointer(), pointers);
  const json::json_pointer target =
      pointers[std::uniform_int_distribution<std::size_t>(1, pointers.size() - 1)(random)];
  const int kind = std::uniform_int_distribution<int>(0, 9)(random);
  if (kind == 0) {
    json& parent = scene[target.parent_pointer()];
    if (parent.is_object()) {
      parent.erase(target.back());
    } else {
      parent.erase(std::stoul(target.back()));
    }
  } else if (kind == 1 && scene[target.parent_pointer()].is_array()) {
    scene[target.parent_pointer()].push_back(scene[target]);
  } else {
    scene[target] = kReplacements[std::uniform_int_distribution<std::size_t>(0, std::size(kReplacements) - 1)(random)];
  }
  return scene;
}

bool isFiniteWorld(const drape::World& world) {
  for (int c = 0; c < world.clothCount(); ++c) {
    const drape::ClothView view = world.cloth(world.clothId(c));
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      if (!std::isfinite(view.x[k]) || !std::isfinite(view.y[k]) || !std::isfinite(view.z[k])) return false;
    }
  }
  return true;
}

struct Tally {
  int rejected = 0;
  int stepped = 0;
};

/// Loads a text; on success steps it a little. Fails the test on an escaped exception, a message that
/// does not name the file, or a NaN the step did not flag.
void loadAndStep(const std::string& text, Tally& tally) {
  const drape_scene::SceneResult result = drape_scene::parseScene(text, "fuzz.json");
  if (!result.ok()) {
    ++tally.rejected;
    ASSERT_EQ(result.error.rfind("fuzz.json: ", 0), 0u) << result.error;
    return;
  }
  // Very large cloths are legal but slow; the mutation test only steps small worlds.
  std::int64_t particles = 0;
  for (const auto& cloth : result.scene->cloths) {
    particles += cloth.mesh ? static_cast<std::int64_t>(cloth.mesh->def.positions.size())
                            : std::int64_t{cloth.cloth.resolutionU} * cloth.cloth.resolutionV;
  }
  if (particles > 20000 || result.scene->world.solver.substeps * result.scene->world.solver.iterations > 200) return;
  drape_scene::SceneWorld scene = drape_scene::buildWorld(*result.scene);
  ++tally.stepped;
  for (int step = 0; step < 5; ++step) {
    const drape::StepResult stepped = drape_scene::stepScene(scene);
    if ((stepped.flags & drape::kStepNonFinite) != 0) return;  // reported, as it must be
    ASSERT_TRUE(isFiniteWorld(scene.world)) << "unflagged non-finite state:\n" << text;
  }
}

class SceneMutation : public testing::TestWithParam<const char*> {};

TEST_P(SceneMutation, EveryMutationLoadsAndStepsOrIsRejectedWithAMessage) {
  const std::string original = drape::test::readFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + GetParam());
  const json scene = json::parse(original);
  std::mt19937 random(12345);
  Tally tally;
  for (int trial = 0; trial < 1500; ++trial) {
    json mutated = mutate(scene, random);
    if (trial % 3 == 0) mutated = mutate(mutated, random);  // sometimes two changes at once
    ASSERT_NO_FATAL_FAILURE(loadAndStep(mutated.dump(), tally)) << "trial " << trial;
  }
  // Truncated text: every prefix of the file at 97 cut points.
  for (std::size_t cut = 0; cut < original.size(); cut += original.size() / 97 + 1) {
    ASSERT_NO_FATAL_FAILURE(loadAndStep(original.substr(0, cut), tally)) << "cut at " << cut;
  }
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, SceneMutation, testing::Values("hanging.json", "net.json", "rail.json"),
                         [](const testing::TestParamInfo<const char*>& scene) {
                           return std::string(scene.param).substr(0, std::string(scene.param).find('.'));
                         });

}  // namespace
