// Colliders in scene files: every shape loads onto the library's definitions, every bad field is
// refused naming it, a mesh collider comes from an OBJ file beside the scene, scripted oscillation
// puts a collider where its formula says after any number of steps, and the dump reports colliders.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <variant>

#include "drape/drape.h"
#include "drape_scene/dump.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_motion.h"
#include "drape_scene/scene_world.h"
#include "temporary_directory.h"

namespace {

using drape_scene::parseScene;
using drape_scene::SceneResult;
using nlohmann::json;

constexpr const char* kFile = "test.json";

/// A scene of one cloth and the given colliders.
json sceneWith(const json& colliders) {
  json scene = json::parse(R"({"timestep": 0.01, "cloths": [{"name": "sheet", "origin": [-1, 2, 0],
                                "axis_v": [0, 0, 1], "size": [2, 2], "resolution": [6, 6]}]})");
  scene["colliders"] = colliders;
  return scene;
}

SceneResult parse(const json& scene) { return parseScene(scene.dump(), kFile); }

/// The one collider of a scene made of it, which must load.
drape_scene::NamedCollider loadOne(const json& collider) {
  const SceneResult result = parse(sceneWith(json::array({collider})));
  EXPECT_TRUE(result.ok()) << result.error;
  return result.ok() ? result.scene->colliders.at(0) : drape_scene::NamedCollider{};
}

/// Passes when a scene with this one collider fails with a message "test.json: <fieldPath>: ..."
/// that contains the words.
::testing::AssertionResult failsAt(const json& collider, const std::string& fieldPath, const std::string& words) {
  const SceneResult result = parse(sceneWith(json::array({collider})));
  if (result.ok()) return ::testing::AssertionFailure() << "the collider was accepted: " << collider.dump();
  const std::string prefix = std::string(kFile) + ": " + fieldPath + ": ";
  if (result.error.rfind(prefix, 0) != 0 || result.error.find(words) == std::string::npos)
    return ::testing::AssertionFailure() << "message \"" << result.error << "\" is not \"" << prefix << "..." << words
                                         << "...\"";
  return ::testing::AssertionSuccess();
}

/// collider with one field set to value.
json with(json collider, const std::string& key, const json& value) {
  collider[key] = value;
  return collider;
}

// ----- good colliders -----

TEST(SceneColliders, EveryShapeLoadsOntoTheLibrarysDefinition) {
  EXPECT_TRUE(std::holds_alternative<drape::PlaneShape>(loadOne({{"shape", "plane"}}).collider.shape));
  const auto sphere = loadOne({{"shape", "sphere"}, {"radius", 0.3}}).collider.shape;
  ASSERT_TRUE(std::holds_alternative<drape::SphereShape>(sphere));
  EXPECT_FLOAT_EQ(std::get<drape::SphereShape>(sphere).radius, 0.3f);
  const auto capsule = loadOne({{"shape", "capsule"}, {"radius", 0.1}, {"half_height", 0.7}}).collider.shape;
  ASSERT_TRUE(std::holds_alternative<drape::CapsuleShape>(capsule));
  EXPECT_FLOAT_EQ(std::get<drape::CapsuleShape>(capsule).radius, 0.1f);
  EXPECT_FLOAT_EQ(std::get<drape::CapsuleShape>(capsule).halfHeight, 0.7f);
  const auto box = loadOne({{"shape", "box"}, {"half_extents", {0.5, 0.25, 2}}}).collider.shape;
  ASSERT_TRUE(std::holds_alternative<drape::BoxShape>(box));
  EXPECT_EQ(std::get<drape::BoxShape>(box).halfExtents, (drape::Vec3{0.5f, 0.25f, 2.0f}));
}

TEST(SceneColliders, CommonFieldsAreReadAndAbsentOnesTakeTheLibraryDefaults) {
  const drape_scene::NamedCollider plain = loadOne({{"shape", "sphere"}, {"radius", 1}});
  const drape::ColliderDef defaults;
  EXPECT_EQ(plain.name, "");
  EXPECT_EQ(plain.collider.transform.position, drape::Vec3{});
  EXPECT_EQ(plain.collider.transform.rotation, drape::Quat{});
  EXPECT_EQ(plain.collider.linearVelocity, drape::Vec3{});
  EXPECT_EQ(plain.collider.angularVelocity, drape::Vec3{});
  EXPECT_EQ(plain.collider.friction, defaults.friction);
  EXPECT_EQ(plain.collider.staticFriction, defaults.staticFriction);
  EXPECT_FALSE(plain.oscillation.has_value());

  const drape_scene::NamedCollider full = loadOne({{"name", "post"},
                                                   {"shape", "box"},
                                                   {"half_extents", {1, 1, 1}},
                                                   {"position", {1, 2, 3}},
                                                   {"rotation", {{"axis", {0, 0, 2}}, {"degrees", 90}}},
                                                   {"velocity", {0.5, 0, 0}},
                                                   {"angular_velocity", {0, 1, 0}},
                                                   {"friction", 0.2},
                                                   {"static_friction", 0.9}});
  EXPECT_EQ(full.name, "post");
  EXPECT_EQ(full.collider.transform.position, (drape::Vec3{1.0f, 2.0f, 3.0f}));
  const drape::Quat q = full.collider.transform.rotation;
  EXPECT_NEAR(q.z, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(q.w, std::sqrt(0.5f), 1e-6f);
  // 90 degrees about z takes x to y.
  const drape::Vec3 turned = drape::rotate(q, {1.0f, 0.0f, 0.0f});
  EXPECT_NEAR(turned.y, 1.0f, 1e-6f);
  EXPECT_EQ(full.collider.linearVelocity, (drape::Vec3{0.5f, 0.0f, 0.0f}));
  EXPECT_EQ(full.collider.angularVelocity, (drape::Vec3{0.0f, 1.0f, 0.0f}));
  EXPECT_FLOAT_EQ(full.collider.friction, 0.2f);
  EXPECT_FLOAT_EQ(full.collider.staticFriction, 0.9f);
}

TEST(SceneColliders, RotationMayBeAUnitQuaternion) {
  const drape::Quat q =
      loadOne({{"shape", "plane"}, {"rotation", {0, 0, 0.7071068, 0.7071068}}}).collider.transform.rotation;
  EXPECT_NEAR(q.z, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(q.w, std::sqrt(0.5f), 1e-6f);
  EXPECT_TRUE(drape::isUnitQuat(q));
}

TEST(SceneColliders, OscillationIsReadAndBuildsAScriptedCollider) {
  const SceneResult result =
      parse(sceneWith(json::array({{{"shape", "sphere"}, {"radius", 0.2}},
                                   {{"shape", "capsule"},
                                    {"radius", 0.1},
                                    {"half_height", 1},
                                    {"position", {0, 1, 0}},
                                    {"oscillation", {{"amplitude", {0, 0, 0.5}}, {"period", 2}}}}})));
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_TRUE(result.scene->colliders[1].oscillation.has_value());
  EXPECT_EQ(result.scene->colliders[1].oscillation->amplitude, (drape::Vec3{0.0f, 0.0f, 0.5f}));
  EXPECT_FLOAT_EQ(result.scene->colliders[1].oscillation->period, 2.0f);
  const drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  EXPECT_EQ(built.world.colliderCount(), 2);
  ASSERT_EQ(built.colliders.size(), 2u);
  EXPECT_EQ(built.colliders[1], drape::ColliderId{1});
  ASSERT_EQ(built.scripted.size(), 1u);
  EXPECT_EQ(built.scripted[0].id, drape::ColliderId{1});
}

TEST(SceneColliders, ColliderNamesShareTheScenesNames) {
  EXPECT_TRUE(
      failsAt({{"name", "sheet"}, {"shape", "plane"}}, "colliders[0].name", "\"sheet\" is also cloths[0].name"));
  EXPECT_TRUE(failsAt({{"name", "a#1"}, {"shape", "plane"}}, "colliders[0].name", "without '#'"));
  const SceneResult twice = parse(sceneWith(json::array(
      {{{"name", "wall"}, {"shape", "plane"}}, {{"shape", "plane"}}, {{"name", "wall"}, {"shape", "plane"}}})));
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error,
            "test.json: colliders[2].name: expected a unique name, but \"wall\" is also colliders[0].name");
}

// ----- bad colliders -----

TEST(SceneCollidersErrors, TheShapeIsRequiredAndOneOfTheFive) {
  EXPECT_TRUE(failsAt(json::object(), "colliders[0].shape", "missing required field"));
  EXPECT_TRUE(failsAt({{"shape", "cube"}}, "colliders[0].shape", R"(expected "plane", "sphere", "capsule", "box")"));
  EXPECT_TRUE(failsAt({{"shape", 3}}, "colliders[0].shape", "got 3"));
  EXPECT_TRUE(failsAt({{"shape", "plane"}, {"radius", 1}}, "colliders[0].radius", "unknown field"));
  EXPECT_TRUE(failsAt({{"shape", "sphere"}, {"radius", 1}, {"half_extents", {1, 1, 1}}}, "colliders[0].half_extents",
                      "unknown field (expected one of: name, shape"));
  EXPECT_TRUE(
      failsAt({{"shape", "box"}, {"half_extents", {1, 1, 1}}, {"radus", 1}}, "colliders[0].radus", "unknown field"));
  const SceneResult notAList = parse(sceneWith(json::object()));
  EXPECT_EQ(notAList.error, "test.json: colliders: expected an array, got an object");
  EXPECT_TRUE(parse(sceneWith(json::array({1}))).error.find("colliders[0]: expected an object") != std::string::npos);
}

TEST(SceneCollidersErrors, ShapeDimensionsAreRequiredAndWithinTheLibrarysLimits) {
  EXPECT_TRUE(failsAt({{"shape", "sphere"}}, "colliders[0].radius", "missing required field"));
  EXPECT_TRUE(failsAt({{"shape", "sphere"}, {"radius", 0}}, "colliders[0].radius", "(0, 10000]"));
  EXPECT_TRUE(failsAt({{"shape", "sphere"}, {"radius", 1e5}}, "colliders[0].radius", "(0, 10000]"));
  EXPECT_TRUE(failsAt({{"shape", "capsule"}, {"radius", 1}}, "colliders[0].half_height", "missing required field"));
  EXPECT_TRUE(failsAt({{"shape", "capsule"}, {"radius", 1}, {"half_height", -1}}, "colliders[0].half_height",
                      "from 0 to 10000"));
  EXPECT_TRUE(failsAt({{"shape", "capsule"}, {"radius", -1}, {"half_height", 1}}, "colliders[0].radius", "(0, 10000]"));
  EXPECT_TRUE(failsAt({{"shape", "box"}}, "colliders[0].half_extents", "missing required field"));
  EXPECT_TRUE(failsAt({{"shape", "box"}, {"half_extents", {1, 0, 1}}}, "colliders[0].half_extents",
                      "each in (0, 10000], got [1,0,1]"));
  EXPECT_TRUE(failsAt({{"shape", "box"}, {"half_extents", {1, 1}}}, "colliders[0].half_extents", "three half sides"));
  EXPECT_TRUE(failsAt({{"shape", "box"}, {"half_extents", {1, 1, 2e4}}}, "colliders[0].half_extents", "(0, 10000]"));
  // Exactly at the limit is accepted.
  EXPECT_TRUE(parse(sceneWith({{{"shape", "sphere"}, {"radius", drape::kMaxColliderSize}}})).ok());
}

TEST(SceneCollidersErrors, PlacementAndMotionAreWithinTheLibrarysLimits) {
  const json ball = {{"shape", "sphere"}, {"radius", 1}};
  EXPECT_TRUE(failsAt(with(ball, "position", {0, 2e4, 0}), "colliders[0].position", "from -10000 to 10000 m"));
  EXPECT_TRUE(failsAt(with(ball, "position", {0, 1}), "colliders[0].position", "three finite numbers"));
  EXPECT_TRUE(failsAt(with(ball, "rotation", "up"), "colliders[0].rotation", R"(expected {"axis")"));
  EXPECT_TRUE(failsAt(with(ball, "rotation", {0, 0, 1}), "colliders[0].rotation", "unit quaternion"));
  EXPECT_TRUE(failsAt(with(ball, "rotation", {0, 0, 1, 1}), "colliders[0].rotation", "of length 1"));
  EXPECT_TRUE(
      failsAt(with(ball, "rotation", {{"axis", {0, 0, 0}}, {"degrees", 5}}), "colliders[0].rotation.axis", "non-zero"));
  EXPECT_TRUE(failsAt(with(ball, "rotation", {{"axis", {0, 1, 0}}}), "colliders[0].rotation.degrees",
                      "missing required field"));
  EXPECT_TRUE(failsAt(with(ball, "rotation", {{"axis", {0, 1, 0}}, {"degrees", 5}, {"turns", 1}}),
                      "colliders[0].rotation.turns", "unknown field"));
  EXPECT_TRUE(failsAt(with(ball, "velocity", {2e4, 0, 0}), "colliders[0].velocity", "at most 10000 m/s"));
  EXPECT_TRUE(
      failsAt(with(ball, "angular_velocity", {0, 2000, 0}), "colliders[0].angular_velocity", "at most 1000 rad/s"));
  EXPECT_TRUE(failsAt(with(ball, "friction", -0.1), "colliders[0].friction", "from 0 to 100"));
  EXPECT_TRUE(failsAt(with(ball, "friction", 101), "colliders[0].friction", "from 0 to 100"));
  EXPECT_TRUE(failsAt(with(ball, "static_friction", -1), "colliders[0].static_friction", "from 0 to 100"));
  EXPECT_TRUE(failsAt(with(ball, "static_friction", "high"), "colliders[0].static_friction", "got \"high\""));
}

TEST(SceneCollidersErrors, OscillationIsChecked) {
  const json pole = {{"shape", "capsule"}, {"radius", 0.1}, {"half_height", 1}};
  const auto swinging = [&](const json& oscillation) { return with(pole, "oscillation", oscillation); };
  EXPECT_TRUE(failsAt(swinging({{"period", 1}}), "colliders[0].oscillation.amplitude", "missing required field"));
  EXPECT_TRUE(failsAt(swinging({{"amplitude", {1, 0, 0}}}), "colliders[0].oscillation.period", "missing required"));
  EXPECT_TRUE(failsAt(swinging({{"amplitude", {1, 0, 0}}, {"period", 0}}), "colliders[0].oscillation.period",
                      "expected a period in seconds > 0"));
  EXPECT_TRUE(failsAt(swinging({{"amplitude", {1, 0, 0}}, {"period", 1}, {"phase", 0}}),
                      "colliders[0].oscillation.phase", "unknown field"));
  EXPECT_TRUE(failsAt(swinging({{"amplitude", {1, 0}}, {"period", 1}}), "colliders[0].oscillation.amplitude",
                      "three finite numbers"));
  // |amplitude| 2 pi / period: 1 m at 1e-4 s would be 62832 m/s.
  EXPECT_TRUE(failsAt(swinging({{"amplitude", {1, 0, 0}}, {"period", 1e-4}}), "colliders[0].oscillation.period",
                      "at most 10000 m/s, got 62831.9 m/s"));
  EXPECT_TRUE(failsAt(with(swinging({{"amplitude", {9000, 0, 0}}, {"period", 100}}), "position", {2000, 0, 0}),
                      "colliders[0].oscillation.amplitude", "within 10000 m of the origin"));
  EXPECT_TRUE(failsAt(with(swinging({{"amplitude", {1, 0, 0}}, {"period", 1}}), "velocity", {1, 0, 0}),
                      "colliders[0].velocity", "no velocity beside an oscillation"));
  EXPECT_TRUE(failsAt(swinging(3), "colliders[0].oscillation", "expected an object"));
}

// ----- mesh colliders -----

class SceneMeshCollider : public drape::test::TemporaryDirectoryTest {
 protected:
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  /// Loads a scene file in the directory with one collider.
  SceneResult load(const json& collider) const {
    write("scene.json", sceneWith(json::array({collider})).dump());
    return drape_scene::loadSceneFile(path("scene.json"));
  }
};

TEST_F(SceneMeshCollider, AMeshColliderComesFromAnObjBesideTheScene) {
  write("ramp.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const SceneResult result =
      load({{"shape", "mesh"}, {"mesh", "ramp.obj"}, {"scale", 2}, {"thickness", 0.02}, {"position", {0, 0.5, 0}}});
  ASSERT_TRUE(result.ok()) << result.error;
  const drape_scene::NamedCollider& collider = result.scene->colliders[0];
  EXPECT_EQ(collider.meshFile, path("ramp.obj"));
  const auto* mesh = std::get_if<drape::TriangleMeshShape>(&collider.collider.shape);
  ASSERT_NE(mesh, nullptr);
  ASSERT_EQ(mesh->vertices.size(), 4u);
  EXPECT_EQ(mesh->vertices[2], (drape::Vec3{2.0f, 2.0f, 0.0f})) << "scaled, in the collider's frame";
  EXPECT_EQ(mesh->triangles.size(), 6u) << "the quad fanned into two triangles";
  EXPECT_FLOAT_EQ(mesh->thickness, 0.02f);
  // Scale per axis, and the library's default thickness.
  const SceneResult stretched = load({{"shape", "mesh"}, {"mesh", "ramp.obj"}, {"scale", {1, 3, 1}}});
  ASSERT_TRUE(stretched.ok()) << stretched.error;
  const auto& tall = std::get<drape::TriangleMeshShape>(stretched.scene->colliders[0].collider.shape);
  EXPECT_EQ(tall.vertices[2], (drape::Vec3{1.0f, 3.0f, 0.0f}));
  EXPECT_EQ(tall.thickness, drape::TriangleMeshShape{}.thickness);
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  EXPECT_EQ(built.world.colliderCount(), 1);
  for (int step = 0; step < 10; ++step) drape_scene::stepScene(built);
}

TEST_F(SceneMeshCollider, MistakesNameTheField) {
  write("ramp.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto errorOf = [&](const json& collider) {
    const SceneResult result = load(collider);
    EXPECT_FALSE(result.ok());
    return result.error;
  };
  const std::string scene = path("scene.json");
  const json ramp = {{"shape", "mesh"}, {"mesh", "ramp.obj"}};
  EXPECT_EQ(errorOf({{"shape", "mesh"}}), scene + ": colliders[0].mesh: missing required field");
  EXPECT_EQ(errorOf(with(ramp, "mesh", "gone.obj")).rfind(scene + ": colliders[0].mesh: " + path("gone.obj") + ": ", 0),
            0u);
  EXPECT_EQ(errorOf(with(ramp, "mesh", 7)), scene + ": colliders[0].mesh: expected a string, got 7");
  EXPECT_NE(errorOf(with(ramp, "scale", 0)).find("colliders[0].scale: expected a number > 0"), std::string::npos);
  EXPECT_NE(errorOf(with(ramp, "scale", 1e5)).find("colliders[0].scale: expected every vertex"), std::string::npos);
  EXPECT_NE(errorOf(with(ramp, "thickness", -1)).find("colliders[0].thickness: expected a length in metres from 0"),
            std::string::npos);
  EXPECT_NE(errorOf(with(ramp, "radius", 1)).find("colliders[0].radius: unknown field"), std::string::npos);
}

// ----- scripted motion -----

// A collider oscillating about its position is, after any number of steps, where the formula puts
// it (to float rounding), and moves with the velocity of its chord over the step.
TEST(SceneMotion, OscillationPutsTheColliderWhereTheFormulaSaysAfterEveryStep) {
  const json pole = {{"shape", "capsule"},
                     {"radius", 0.05},
                     {"half_height", 0.5},
                     {"position", {0.5, 1, -2}},
                     {"angular_velocity", {0, 0.3, 0}},
                     {"oscillation", {{"amplitude", {0.4, 0, 0.2}}, {"period", 1.3}}}};
  const SceneResult result = parse(sceneWith(json::array({pole})));
  ASSERT_TRUE(result.ok()) << result.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  const double timestep = double{result.scene->world.timestep};
  for (int step = 1; step <= 250; ++step) {
    drape_scene::stepScene(built);
    const double t = step * timestep;
    const double swing = std::sin(2.0 * std::numbers::pi * t / 1.3);
    const drape::ColliderState state = built.world.collider(built.colliders[0]);
    ASSERT_NEAR(state.transform.position.x, 0.5 + 0.4 * swing, 1e-5) << "step " << step;
    ASSERT_NEAR(state.transform.position.y, 1.0, 1e-6) << "step " << step;
    ASSERT_NEAR(state.transform.position.z, -2.0 + 0.2 * swing, 1e-5) << "step " << step;
    // Turning at 0.3 rad/s about y: the local x axis points at angle 0.3 t from world x towards -z.
    const drape::Vec3 axis = drape::rotate(state.transform.rotation, {1.0f, 0.0f, 0.0f});
    ASSERT_NEAR(axis.x, std::cos(0.3 * t), 1e-4) << "step " << step;
    ASSERT_NEAR(axis.z, -std::sin(0.3 * t), 1e-4) << "step " << step;
    const double previous = std::sin(2.0 * std::numbers::pi * (t - timestep) / 1.3);
    ASSERT_NEAR(state.linearVelocity.x, 0.4 * (swing - previous) / timestep, 1e-3) << "step " << step;
  }
  // And scriptedPose is that formula.
  const drape::Transform pose = drape_scene::scriptedPose(built.scripted[0], 0.325);  // a quarter period
  EXPECT_NEAR(pose.position.x, 0.9f, 1e-6f);
  EXPECT_NEAR(pose.position.z, -1.8f, 1e-6f);
}

// The cloth feels the pole it is pushed by: a curtain hanging in the pole's path is pushed aside as
// far as the pole swings, and the same run gives the same bytes.
TEST(SceneMotion, AnOscillatingPolePushesAHangingCurtainTheSameWayEveryRun) {
  const json scene = json::parse(R"({"timestep": 0.016666666666666666, "substeps": 4, "iterations": 4,
      "cloths": [{"name": "curtain", "origin": [-0.5, 2, 0], "size": [1, 1.5], "resolution": [12, 16],
                  "pinned": "first-row"}],
      "colliders": [{"shape": "capsule", "radius": 0.06, "half_height": 1.5, "position": [0, 1.2, -0.3],
                     "rotation": {"axis": [1, 0, 0], "degrees": 90},
                     "oscillation": {"amplitude": [0, 0, 0.6], "period": 4}}]})");
  const SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  const auto run = [&] {
    drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
    for (int step = 0; step < 60; ++step) drape_scene::stepScene(built);  // 1 s: the pole at its farthest
    const drape::ClothView view = built.world.cloth(built.cloths[0]);
    return std::vector<float>(view.z.begin(), view.z.end());
  };
  const std::vector<float> z = run();
  float farthest = 0.0f;
  for (float value : z) farthest = std::max(farthest, value);
  EXPECT_GT(farthest, 0.2f) << "the pole, now at z = 0.3, has pushed the curtain ahead of it";
  EXPECT_EQ(z, run());
}

// ----- the dump -----

TEST(SceneDumpColliders, TheDumpHasEveryColliderWhereTheWorldHasIt) {
  const SceneResult result = parse(sceneWith(
      json::array({{{"name", "table"}, {"shape", "box"}, {"half_extents", {1, 0.1, 1}}, {"position", {0, 0.9, 0}}},
                   {{"shape", "sphere"},
                    {"radius", 0.2},
                    {"position", {0, 2, 0}},
                    {"oscillation", {{"amplitude", {1, 0, 0}}, {"period", 0.4}}}}})));
  ASSERT_TRUE(result.ok()) << result.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  drape_scene::SphereHistory history(*result.scene, built);
  for (int step = 0; step < 10; ++step) drape_scene::stepScene(built);  // 0.1 s: a quarter swing
  const json dump = json::parse(drape_scene::dumpText(*result.scene, built, history));
  ASSERT_EQ(dump["colliders"].size(), 2u);
  EXPECT_EQ(dump["colliders"][0]["name"], "table");
  EXPECT_EQ(dump["colliders"][0]["position"], json::parse("[0, 0.9, 0]"));
  EXPECT_EQ(dump["colliders"][0]["rotation"], json::parse("[0, 0, 0, 1]"));
  EXPECT_EQ(dump["colliders"][1]["name"], "");
  EXPECT_NEAR(dump["colliders"][1]["position"][0].get<double>(), 1.0, 1e-5);
  EXPECT_EQ(dump["colliders"][1]["angular_velocity"], json::parse("[0, 0, 0]"));
  // A scene without colliders dumps none, as before colliders existed.
  const SceneResult bare = parse(sceneWith(json::array()));
  ASSERT_TRUE(bare.ok());
  const drape_scene::SceneWorld bareWorld = drape_scene::buildWorld(*bare.scene);
  EXPECT_FALSE(
      json::parse(drape_scene::dumpText(*bare.scene, bareWorld, drape_scene::SphereHistory(*bare.scene, bareWorld)))
          .contains("colliders"));
}

// ----- shipped scenes -----

TEST(SceneColliders, TheShippedColliderScenesLoadWithTheirColliders) {
  for (const char* name : {"tablecloth.json", "rail.json"}) {
    const SceneResult result = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name);
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_GE(result.scene->colliders.size(), 1u) << name;
  }
}

}  // namespace
