// Scene files: every kind of bad input gives one message naming the file and the field path; good
// files map onto the library's definitions, with the library's defaults for absent fields.

#include "drape_scene/scene_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "drape/world.h"
#include "drape_scene/dump.h"
#include "drape_scene/scene_world.h"

namespace {

using drape_scene::parseScene;
using drape_scene::SceneResult;
using nlohmann::json;

constexpr const char* kFile = "test.json";

/// A small scene that passes validation; each test breaks one field of it.
json validScene() {
  return json::parse(R"({
    "description": "test scene",
    "timestep": 0.01,
    "substeps": 2,
    "iterations": 8,
    "tolerance": 0.0005,
    "gravity": [0, -9.81, 0],
    "damping": 0.1,
    "ground": {"height": -0.5, "friction": 0.4},
    "camera": {"position": [0, 2, 6], "target": [0, 1, 0], "fov": 50},
    "cloths": [{"name": "sheet", "origin": [-1, 2, 0], "axis_u": [1, 0, 0], "axis_v": [0, 0, 1],
                "size": [2, 1], "resolution": [10, 5], "mass": 2, "pinned": "corners"}],
    "spheres": [{"name": "ball", "position": [0, 3, 0], "velocity": [1, 0, 0], "radius": 0.2, "mass": 0.5}],
    "cannons": [{"name": "cannon", "position": [0, 1, 5], "direction": [0, 0, -1], "speed": 10,
                 "radius": 0.1, "mass": 1, "fire_at": [0.5, 1.0]}]
  })");
}

SceneResult parse(const json& scene) { return parseScene(scene.dump(), kFile); }

/// Passes when parsing fails with a message that starts "test.json: <fieldPath>: " and contains
/// the given words.
::testing::AssertionResult failsAt(const json& scene, const std::string& fieldPath, const std::string& words = "") {
  const SceneResult result = parse(scene);
  if (result.ok()) return ::testing::AssertionFailure() << "the scene was accepted";
  const std::string prefix = std::string(kFile) + ": " + fieldPath + ": ";
  if (result.error.rfind(prefix, 0) != 0)
    return ::testing::AssertionFailure() << "message \"" << result.error << "\" does not start with \"" << prefix
                                         << "\"";
  if (result.error.find(words) == std::string::npos)
    return ::testing::AssertionFailure() << "message \"" << result.error << "\" does not contain \"" << words << "\"";
  return ::testing::AssertionSuccess();
}

/// Passes when text fails to parse with a message that contains the words.
::testing::AssertionResult textFailsWith(const std::string& text, const std::string& words) {
  const SceneResult result = parseScene(text, kFile);
  if (result.ok()) return ::testing::AssertionFailure() << "the text was accepted";
  if (result.error.rfind(std::string(kFile) + ": ", 0) != 0 || result.error.find(words) == std::string::npos)
    return ::testing::AssertionFailure() << "message \"" << result.error << "\" lacks \"" << words << "\"";
  return ::testing::AssertionSuccess();
}

// ----- good scenes -----

TEST(SceneFile, ValidSceneMapsEveryFieldOntoTheDefinitions) {
  const SceneResult result = parse(validScene());
  ASSERT_TRUE(result.ok()) << result.error;
  const drape_scene::Scene& scene = *result.scene;
  EXPECT_EQ(scene.path, kFile);
  EXPECT_EQ(scene.description, "test scene");
  EXPECT_FLOAT_EQ(scene.world.timestep, 0.01f);
  EXPECT_EQ(scene.world.solver.substeps, 2);
  EXPECT_EQ(scene.world.solver.iterations, 8);
  EXPECT_FLOAT_EQ(scene.world.solver.tolerance, 0.0005f);
  EXPECT_EQ(scene.world.gravity, (drape::Vec3{0.0f, -9.81f, 0.0f}));
  EXPECT_FLOAT_EQ(scene.world.damping, 0.1f);
  ASSERT_TRUE(scene.world.ground.has_value());
  EXPECT_FLOAT_EQ(scene.world.ground->height, -0.5f);
  EXPECT_FLOAT_EQ(scene.world.ground->friction, 0.4f);
  ASSERT_TRUE(scene.camera.has_value());
  EXPECT_EQ(scene.camera->position, (drape::Vec3{0.0f, 2.0f, 6.0f}));
  EXPECT_EQ(scene.camera->target, (drape::Vec3{0.0f, 1.0f, 0.0f}));
  EXPECT_FLOAT_EQ(scene.camera->fov, 50.0f);

  ASSERT_EQ(scene.cloths.size(), 1u);
  const drape::ClothDef& cloth = scene.cloths[0].cloth;
  EXPECT_EQ(scene.cloths[0].name, "sheet");
  EXPECT_EQ(cloth.origin, (drape::Vec3{-1.0f, 2.0f, 0.0f}));
  EXPECT_EQ(cloth.axisV, (drape::Vec3{0.0f, 0.0f, 1.0f}));
  EXPECT_FLOAT_EQ(cloth.sizeU, 2.0f);
  EXPECT_FLOAT_EQ(cloth.sizeV, 1.0f);
  EXPECT_EQ(cloth.resolutionU, 10);
  EXPECT_EQ(cloth.resolutionV, 5);
  EXPECT_FLOAT_EQ(cloth.mass, 2.0f);
  EXPECT_EQ(cloth.pinned, drape::pinnedParticles(drape::PinPattern::Corners, 10, 5));

  ASSERT_EQ(scene.spheres.size(), 1u);
  EXPECT_EQ(scene.spheres[0].name, "ball");
  EXPECT_EQ(scene.spheres[0].sphere.velocity, (drape::Vec3{1.0f, 0.0f, 0.0f}));
  EXPECT_FLOAT_EQ(scene.spheres[0].sphere.radius, 0.2f);

  ASSERT_EQ(scene.cannons.size(), 1u);
  const drape::CannonDef& cannon = scene.cannons[0].cannon;
  EXPECT_EQ(scene.cannons[0].name, "cannon");
  EXPECT_FLOAT_EQ(cannon.launch.speed, 10.0f);
  EXPECT_FLOAT_EQ(cannon.launch.radius, 0.1f);
  EXPECT_EQ(cannon.fireTimes, (std::vector<float>{0.5f, 1.0f}));
}

TEST(SceneFile, AbsentFieldsTakeTheLibraryDefaults) {
  const SceneResult result = parseScene(R"({"cloths": [{"name": "c", "origin": [0, 1, 0]}],
                                            "spheres": [{"name": "s", "position": [0, 2, 0]}],
                                            "cannons": [{"name": "k", "position": [0, 0, 3]}]})",
                                        kFile);
  ASSERT_TRUE(result.ok()) << result.error;
  const drape_scene::Scene& scene = *result.scene;
  const drape::WorldDef world;
  EXPECT_EQ(scene.world.timestep, world.timestep);
  EXPECT_EQ(scene.world.solver.substeps, world.solver.substeps);
  EXPECT_EQ(scene.world.solver.iterations, world.solver.iterations);
  EXPECT_EQ(scene.world.solver.tolerance, world.solver.tolerance);
  EXPECT_EQ(scene.world.solver.sqrtApproximation, world.solver.sqrtApproximation);
  EXPECT_EQ(scene.world.gravity, world.gravity);
  EXPECT_EQ(scene.world.wind, world.wind);
  EXPECT_FALSE(scene.world.air.has_value());
  EXPECT_EQ(scene.world.damping, world.damping);
  EXPECT_FALSE(scene.world.ground.has_value());
  EXPECT_EQ(scene.world.bounds.min, world.bounds.min);
  EXPECT_EQ(scene.world.bounds.max, world.bounds.max);
  EXPECT_EQ(scene.world.maxSpheres, world.maxSpheres);
  EXPECT_EQ(scene.world.maxContacts, world.maxContacts);
  EXPECT_EQ(scene.world.restSpeed, world.restSpeed);
  EXPECT_EQ(scene.world.cullRestSeconds, world.cullRestSeconds);
  EXPECT_FALSE(scene.camera.has_value());
  EXPECT_TRUE(scene.description.empty());

  const drape::ClothDef cloth;
  const drape::ClothDef& parsed = scene.cloths[0].cloth;
  EXPECT_EQ(parsed.axisU, cloth.axisU);
  EXPECT_EQ(parsed.axisV, cloth.axisV);
  EXPECT_EQ(parsed.sizeU, cloth.sizeU);
  EXPECT_EQ(parsed.resolutionU, cloth.resolutionU);
  EXPECT_EQ(parsed.resolutionV, cloth.resolutionV);
  EXPECT_EQ(parsed.mass, cloth.mass);
  EXPECT_EQ(parsed.thickness, cloth.thickness);
  EXPECT_EQ(parsed.friction, cloth.friction);
  EXPECT_EQ(parsed.staticFriction, cloth.staticFriction);
  EXPECT_TRUE(parsed.pinned.empty());
  EXPECT_EQ(parsed.bend.enabled, cloth.bend.enabled);
  EXPECT_EQ(parsed.shear.stiffness, cloth.shear.stiffness);
  EXPECT_FALSE(parsed.selfCollision);

  const drape::SphereDef sphere;
  EXPECT_EQ(scene.spheres[0].sphere.radius, sphere.radius);
  EXPECT_EQ(scene.spheres[0].sphere.mass, sphere.mass);
  const drape::CannonDef cannon;
  EXPECT_EQ(scene.cannons[0].cannon.direction, cannon.direction);
  EXPECT_EQ(scene.cannons[0].cannon.launch.speed, cannon.launch.speed);
  EXPECT_TRUE(scene.cannons[0].cannon.fireTimes.empty());
}

TEST(SceneFile, OptionalWorldAndClothFieldsAreRead) {
  json scene = validScene();
  scene["wind"] = {1, 0, 0.5};
  scene["sqrt_approximation"] = true;
  scene["bounds"] = {{"min", {-5, -1, -5}}, {"max", {5, 10, 5}}};
  scene["max_spheres"] = 7;
  scene["max_contacts"] = 100;
  scene["rest_speed"] = 0.1;
  scene["cull_rest_seconds"] = 3;
  scene["cloths"][0]["thickness"] = 0.02;
  scene["cloths"][0]["friction"] = 0.3;
  scene["cloths"][0]["static_friction"] = 0.7;
  scene["cloths"][0]["structural"] = {{"stiffness", 0.9}};
  scene["cloths"][0]["shear"] = {{"enabled", false}};
  scene["cloths"][0]["bend"] = {{"compliance", 0.001}, {"stiffness", 0.5}};
  const SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  const drape::WorldDef& world = result.scene->world;
  EXPECT_EQ(world.wind, (drape::Vec3{1.0f, 0.0f, 0.5f}));
  EXPECT_TRUE(world.solver.sqrtApproximation);
  EXPECT_EQ(world.bounds.min, (drape::Vec3{-5.0f, -1.0f, -5.0f}));
  EXPECT_EQ(world.bounds.max, (drape::Vec3{5.0f, 10.0f, 5.0f}));
  EXPECT_EQ(world.maxSpheres, 7);
  EXPECT_EQ(world.maxContacts, 100);
  EXPECT_FLOAT_EQ(world.restSpeed, 0.1f);
  EXPECT_FLOAT_EQ(world.cullRestSeconds, 3.0f);
  const drape::ClothDef& cloth = result.scene->cloths[0].cloth;
  EXPECT_FLOAT_EQ(cloth.thickness, 0.02f);
  EXPECT_FLOAT_EQ(cloth.friction, 0.3f);
  EXPECT_FLOAT_EQ(cloth.staticFriction, 0.7f);
  EXPECT_FLOAT_EQ(cloth.structural.stiffness, 0.9f);
  EXPECT_TRUE(cloth.structural.enabled);
  EXPECT_FALSE(cloth.shear.enabled);
  EXPECT_FLOAT_EQ(cloth.bend.compliance, 0.001f);
  EXPECT_FLOAT_EQ(cloth.bend.stiffness, 0.5f);
}

TEST(SceneFile, SelfCollisionIsOffUnlessTheClothAsksAndReachesTheWorld) {
  json scene = validScene();
  scene["cloths"].push_back({{"name", "pile"}, {"origin", {0, 3, 0}}, {"self_collision", true}});
  scene["cloths"].push_back({{"name", "flat"}, {"origin", {0, 4, 0}}, {"self_collision", false}});
  const SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_FALSE(result.scene->cloths[0].cloth.selfCollision) << "absent: the library's default";
  EXPECT_TRUE(result.scene->cloths[1].cloth.selfCollision);
  EXPECT_FALSE(result.scene->cloths[2].cloth.selfCollision);
  const drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  EXPECT_FALSE(built.world.selfCollision(built.cloths[0]));
  EXPECT_TRUE(built.world.selfCollision(built.cloths[1]));
  EXPECT_FALSE(built.world.selfCollision(built.cloths[2]));
}

TEST(SceneFileErrors, SelfCollisionMustBeABoolean) {
  json scene = validScene();
  scene["cloths"][0]["self_collision"] = "yes";
  EXPECT_TRUE(failsAt(scene, "cloths[0].self_collision", "expected true or false, got \"yes\""));
  scene["cloths"][0]["self_collision"] = 1;
  EXPECT_TRUE(failsAt(scene, "cloths[0].self_collision", "expected true or false, got 1"));
}

TEST(SceneFile, AirFieldsAreReadAndAbsentOnesTakeTheLibraryDefaults) {
  json scene = validScene();
  scene["air"] = {{"wind", {4, 0, -1}},
                  {"density", 1.1},
                  {"drag_coefficient", 0.9},
                  {"lift_coefficient", 0.4},
                  {"gust", {{"amplitude", 0.3}, {"length_scale", 2.5}, {"period", 1.5}, {"seed", 4294967295u}}}};
  SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_TRUE(result.scene->world.air.has_value());
  const drape::AirDef& air = *result.scene->world.air;
  EXPECT_EQ(air.wind, (drape::Vec3{4.0f, 0.0f, -1.0f}));
  EXPECT_FLOAT_EQ(air.density, 1.1f);
  EXPECT_FLOAT_EQ(air.dragCoefficient, 0.9f);
  EXPECT_FLOAT_EQ(air.liftCoefficient, 0.4f);
  EXPECT_FLOAT_EQ(air.gust.amplitude, 0.3f);
  EXPECT_FLOAT_EQ(air.gust.lengthScale, 2.5f);
  EXPECT_FLOAT_EQ(air.gust.period, 1.5f);
  EXPECT_EQ(air.gust.seed, 4294967295u);

  scene["air"] = json::object();  // air with every default: still air that drags
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_TRUE(result.scene->world.air.has_value());
  const drape::AirDef defaults;
  EXPECT_EQ(result.scene->world.air->wind, defaults.wind);
  EXPECT_EQ(result.scene->world.air->density, defaults.density);
  EXPECT_EQ(result.scene->world.air->dragCoefficient, defaults.dragCoefficient);
  EXPECT_EQ(result.scene->world.air->liftCoefficient, defaults.liftCoefficient);
  EXPECT_EQ(result.scene->world.air->gust.amplitude, defaults.gust.amplitude);
  EXPECT_EQ(result.scene->world.air->gust.lengthScale, defaults.gust.lengthScale);
  EXPECT_EQ(result.scene->world.air->gust.period, defaults.gust.period);
  EXPECT_EQ(result.scene->world.air->gust.seed, defaults.gust.seed);
}

TEST(SceneFileErrors, AirFieldsAreChecked) {
  const auto withAir = [](const json& air) {
    json scene = validScene();
    scene["air"] = air;
    return scene;
  };
  EXPECT_TRUE(failsAt(withAir(3), "air", "expected an object, got 3"));
  EXPECT_TRUE(failsAt(withAir({{"speed", 3}}), "air.speed", "unknown field (expected one of: wind, density,"));
  EXPECT_TRUE(failsAt(withAir({{"wind", {1, 2}}}), "air.wind", "expected three finite numbers [x, y, z], got [1,2]"));
  EXPECT_TRUE(failsAt(withAir({{"wind", {20000, 0, 0}}}), "air.wind",
                      "expected a velocity [x, y, z] of at most 10000 m/s, got [20000,0,0]"));
  EXPECT_TRUE(
      failsAt(withAir({{"density", -1}}), "air.density", "expected a density in kg/m^3 from 0 to 10000, got -1"));
  EXPECT_TRUE(
      failsAt(withAir({{"drag_coefficient", "x"}}), "air.drag_coefficient", "expected a coefficient from 0 to 100"));
  EXPECT_TRUE(failsAt(withAir({{"lift_coefficient", 101}}), "air.lift_coefficient",
                      "expected a coefficient from 0 to 100, got 101"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {1}}}), "air.gust", "expected an object"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {{"amplitude", 11}}}}), "air.gust.amplitude",
                      "expected a fraction of the mean wind speed from 0 to 10, got 11"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {{"length_scale", 0}}}}), "air.gust.length_scale",
                      "expected a length in metres from 0.001 to 1e+06, got 0"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {{"period", 2e6}}}}), "air.gust.period",
                      "expected a time in seconds from 0.001 to 1e+06, got 2000000.0"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {{"seed", -1}}}}), "air.gust.seed",
                      "expected an integer from 0 to 4294967295, got -1"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {{"seed", 4294967296u}}}}), "air.gust.seed", "from 0 to 4294967295"));
  EXPECT_TRUE(failsAt(withAir({{"gust", {{"seed", 1.5}}}}), "air.gust.seed", "expected an integer"));
}

TEST(SceneFile, PatternIsPlainByDefaultAndACheckerHasEightSquaresUnlessTold) {
  json scene = validScene();
  SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.scene->cloths[0].checkerSquares, 0) << "plain";
  scene["cloths"][0]["pattern"] = "checker";
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.scene->cloths[0].checkerSquares, 8);
  scene["cloths"][0]["checker_squares"] = 3;
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.scene->cloths[0].checkerSquares, 3);
  scene["cloths"][0]["pattern"] = "plain";
  scene["cloths"][0].erase("checker_squares");
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.scene->cloths[0].checkerSquares, 0);
}

TEST(SceneFileErrors, PatternAndCheckerSquaresAreChecked) {
  json scene = validScene();
  scene["cloths"][0]["pattern"] = "stripes";
  EXPECT_TRUE(failsAt(scene, "cloths[0].pattern", R"(expected "plain" or "checker", got "stripes")"));
  scene["cloths"][0]["pattern"] = 8;
  EXPECT_TRUE(failsAt(scene, "cloths[0].pattern", R"(expected "plain" or "checker", got 8)"));
  scene["cloths"][0]["pattern"] = "checker";
  for (const json& bad : {json(0), json(1025), json(2.5), json("8")}) {
    scene["cloths"][0]["checker_squares"] = bad;
    EXPECT_TRUE(failsAt(scene, "cloths[0].checker_squares", "expected an integer from 1 to 1024")) << bad;
  }
  scene = validScene();
  scene["cloths"][0]["checker_squares"] = 4;
  EXPECT_TRUE(failsAt(scene, "cloths[0].checker_squares", R"(without "pattern": "checker")"));
  scene["cloths"][0]["pattern"] = "plain";
  EXPECT_TRUE(failsAt(scene, "cloths[0].checker_squares", R"(without "pattern": "checker")"));
}

TEST(SceneFile, PinnedPatternsAndListsPickTheDocumentedParticles) {
  json scene = validScene();
  const auto pinnedFor = [&](const json& pinned) {
    scene["cloths"][0]["pinned"] = pinned;
    const SceneResult result = parse(scene);
    EXPECT_TRUE(result.ok()) << result.error;
    return result.ok() ? result.scene->cloths[0].cloth.pinned : std::vector<drape::GridIndex>{};
  };
  EXPECT_TRUE(pinnedFor("none").empty());
  EXPECT_EQ(pinnedFor("corners").size(), 4u);
  EXPECT_EQ(pinnedFor("first-row").size(), 10u);  // resolution [10, 5]: every i with j = 0
  EXPECT_EQ(pinnedFor("first-row-ends"), (std::vector<drape::GridIndex>{{0, 0}, {9, 0}}));
  EXPECT_EQ(pinnedFor(json::parse("[[0, 0], [9, 4], [3, 2]]")),
            (std::vector<drape::GridIndex>{{0, 0}, {9, 4}, {3, 2}}));
}

TEST(SceneFile, IntegersAreAcceptedWhereNumbersAreExpected) {
  json scene = validScene();
  scene["damping"] = 1;
  scene["cloths"][0]["mass"] = 3;
  const SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.scene->world.damping, 1.0f);
  EXPECT_EQ(result.scene->cloths[0].cloth.mass, 3.0f);
}

TEST(SceneFile, ErrorMessageHasTheDocumentedForm) {
  json scene = validScene();
  scene["cloths"][0]["resolution"] = {1, 30};
  const SceneResult result = parseScene(scene.dump(), "scenes/x.json");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.rfind("scenes/x.json: cloths[0].resolution: expected two integers >= 2", 0), 0u)
      << result.error;
  EXPECT_FALSE(result.scene.has_value());
}

TEST(SceneFile, RepositoryScenesLoad) {
  for (const char* name : {"hanging.json", "net.json"}) {
    const SceneResult result = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name);
    EXPECT_TRUE(result.ok()) << result.error;
    EXPECT_TRUE(result.ok() && result.scene->camera.has_value()) << name;
  }
}

// ----- the file and its syntax -----

TEST(SceneFileErrors, UnreadableFileIsNamed) {
  const std::string missing = "/nonexistent-drape-directory/scene.json";
  const SceneResult result = drape_scene::loadSceneFile(missing);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.rfind(missing + ": cannot read the file", 0), 0u) << result.error;
}

TEST(SceneFileErrors, DirectoryIsNotReadableAsAScene) {
  const std::string directory = std::filesystem::temp_directory_path().string();
  const SceneResult result = drape_scene::loadSceneFile(directory);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.rfind(directory + ": cannot read the file", 0), 0u) << result.error;
}

TEST(SceneFileErrors, BadJsonReportsLineAndColumn) {
  EXPECT_TRUE(textFailsWith("{\n  \"timestep\": 0.01,\n  \"substeps\": ,\n}", "line 3, column"));
  EXPECT_TRUE(textFailsWith("", "invalid JSON"));
}

TEST(SceneFileErrors, NaNAndInfinityLiteralsAreNotJson) {
  EXPECT_TRUE(textFailsWith(R"({"timestep": NaN})", "invalid JSON"));
  EXPECT_TRUE(textFailsWith(R"({"timestep": Infinity})", "invalid JSON"));
}

TEST(SceneFileErrors, NumberBeyondDoubleRangeIsRejected) {
  EXPECT_TRUE(textFailsWith(R"({"timestep": 1e400})", "number overflow"));
}

TEST(SceneFileErrors, TopLevelMustBeAnObject) {
  EXPECT_TRUE(textFailsWith("[1, 2]", "expected a JSON object at the top level"));
}

TEST(SceneFileErrors, FieldGivenTwiceIsRejected) {
  EXPECT_TRUE(textFailsWith(R"({"timestep": 0.01, "timestep": 0.02})", "test.json: timestep: field given twice"));
  EXPECT_TRUE(textFailsWith(R"({"cloths": [{"name": "a", "origin": [0, 0, 0]},
                                            {"name": "b", "origin": [0, 0, 0], "mass": 1, "mass": 2}]})",
                            "test.json: cloths[1].mass: field given twice"));
}

TEST(SceneFileErrors, UnknownFieldsAreRejected) {
  json scene = validScene();
  scene["timstep"] = 0.01;
  EXPECT_TRUE(failsAt(scene, "timstep", "unknown field"));
  scene = validScene();
  scene["cloths"][0]["colour"] = "red";
  EXPECT_TRUE(failsAt(scene, "cloths[0].colour", "unknown field"));
  scene = validScene();
  scene["ground"]["frcition"] = 0.5;
  EXPECT_TRUE(failsAt(scene, "ground.frcition", "friction"));
  scene = validScene();
  scene["cannons"][0]["fire"] = {1};
  EXPECT_TRUE(failsAt(scene, "cannons[0].fire", "unknown field"));
}

// ----- missing fields and wrong types -----

TEST(SceneFileErrors, MissingRequiredFieldsAreNamed) {
  json scene = validScene();
  scene["cloths"][0].erase("name");
  EXPECT_TRUE(failsAt(scene, "cloths[0].name", "missing required field"));
  scene = validScene();
  scene["cloths"][0].erase("origin");
  EXPECT_TRUE(failsAt(scene, "cloths[0].origin", "missing required field"));
  scene = validScene();
  scene["spheres"][0].erase("position");
  EXPECT_TRUE(failsAt(scene, "spheres[0].position", "missing required field"));
  scene = validScene();
  scene["cannons"][0].erase("name");
  EXPECT_TRUE(failsAt(scene, "cannons[0].name", "missing required field"));
  scene = validScene();
  scene["camera"].erase("target");
  EXPECT_TRUE(failsAt(scene, "camera.target", "missing required field"));
}

TEST(SceneFileErrors, WrongTypesAreNamed) {
  json scene = validScene();
  scene["timestep"] = "fast";
  EXPECT_TRUE(failsAt(scene, "timestep", "expected a number of seconds from 1e-05 to 0.1, got \"fast\""));
  scene = validScene();
  scene["substeps"] = 2.5;
  EXPECT_TRUE(failsAt(scene, "substeps", "expected an integer"));
  scene = validScene();
  scene["gravity"] = {0, -9.81};
  EXPECT_TRUE(failsAt(scene, "gravity", "expected three finite numbers"));
  scene = validScene();
  scene["sqrt_approximation"] = "yes";
  EXPECT_TRUE(failsAt(scene, "sqrt_approximation", "expected true or false"));
  scene = validScene();
  scene["description"] = 5;
  EXPECT_TRUE(failsAt(scene, "description", "expected a string"));
  scene = validScene();
  scene["ground"] = 0;
  EXPECT_TRUE(failsAt(scene, "ground", "expected an object"));
  scene = validScene();
  scene["cloths"] = {{"name", "x"}};
  EXPECT_TRUE(failsAt(scene, "cloths", "expected an array"));
  scene = validScene();
  scene["spheres"][0] = 3;
  EXPECT_TRUE(failsAt(scene, "spheres[0]", "expected an object"));
  scene = validScene();
  scene["cloths"][0]["shear"]["enabled"] = "no";
  EXPECT_TRUE(failsAt(scene, "cloths[0].shear.enabled", "expected true or false"));
  scene = validScene();
  scene["cannons"][0]["fire_at"] = 1.0;
  EXPECT_TRUE(failsAt(scene, "cannons[0].fire_at", "expected an array"));
}

// ----- numbers -----

TEST(SceneFileErrors, NumbersBeyondFloatRangeAreRejected) {
  json scene = validScene();
  scene["cloths"][0]["mass"] = 1e39;
  EXPECT_TRUE(failsAt(scene, "cloths[0].mass", "does not fit in a float"));
  scene = validScene();
  scene["gravity"] = {0, -1e39, 0};
  EXPECT_TRUE(failsAt(scene, "gravity", "does not fit in a float"));
  scene = validScene();
  scene["spheres"][0]["velocity"] = {-3.5e38, 0, 0};
  EXPECT_TRUE(failsAt(scene, "spheres[0].velocity", "does not fit in a float"));
}

TEST(SceneFileErrors, MassAndRadiusMustBePositive) {
  for (const double bad : {0.0, -1.0}) {
    json scene = validScene();
    scene["cloths"][0]["mass"] = bad;
    EXPECT_TRUE(failsAt(scene, "cloths[0].mass", "expected a mass in kg from 1e-06"));
    scene = validScene();
    scene["spheres"][0]["mass"] = bad;
    EXPECT_TRUE(failsAt(scene, "spheres[0].mass", "expected a mass in kg from 1e-06"));
    scene = validScene();
    scene["spheres"][0]["radius"] = bad;
    EXPECT_TRUE(failsAt(scene, "spheres[0].radius", "expected a radius in metres in (0, 100]"));
    scene = validScene();
    scene["cannons"][0]["radius"] = bad;
    EXPECT_TRUE(failsAt(scene, "cannons[0].radius", "expected a radius in metres in (0, 100]"));
    scene = validScene();
    scene["cannons"][0]["mass"] = bad;
    EXPECT_TRUE(failsAt(scene, "cannons[0].mass", "expected a mass in kg from 1e-06"));
  }
}

TEST(SceneFileErrors, MassTooSmallForAFloatIsRejected) {
  json scene = validScene();
  scene["cloths"][0]["mass"] = 1e-50;  // rounds to 0 as a float
  EXPECT_TRUE(failsAt(scene, "cloths[0].mass", "expected a mass in kg from 1e-06"));
}

TEST(SceneFileErrors, TimestepMustBePositive) {
  for (const double bad : {0.0, -0.01}) {
    json scene = validScene();
    scene["timestep"] = bad;
    EXPECT_TRUE(failsAt(scene, "timestep", "expected a number of seconds from 1e-05 to 0.1"));
  }
}

TEST(SceneFileErrors, SubstepsAndIterationsMustBeFromOneToTheCap) {
  for (const char* field : {"substeps", "iterations"}) {
    for (const int bad : {0, -1, drape_scene::kMaxSolverCount + 1}) {
      json scene = validScene();
      scene[field] = bad;
      EXPECT_TRUE(failsAt(scene, field, "expected an integer from 1 to 1000")) << field << " = " << bad;
    }
  }
}

TEST(SceneFileErrors, ToleranceDampingAndFrictionMustNotBeNegative) {
  json scene = validScene();
  scene["tolerance"] = -1e-3;
  EXPECT_TRUE(failsAt(scene, "tolerance", "expected a number >= 0"));
  scene = validScene();
  scene["damping"] = -0.1;
  EXPECT_TRUE(failsAt(scene, "damping", "expected a rate in 1/s from 0 to 1000"));
  scene = validScene();
  scene["ground"]["friction"] = -0.5;
  EXPECT_TRUE(failsAt(scene, "ground.friction", "expected a number >= 0"));
}

TEST(SceneFileErrors, OtherWorldSettingsAreChecked) {
  json scene = validScene();
  scene["bounds"] = {{"min", {0, 0, 0}}, {"max", {1, -1, 1}}};
  EXPECT_TRUE(failsAt(scene, "bounds.max", "bounds.min"));
  scene = validScene();
  scene["bounds"] = {{"min", {0, 0, 0}}};
  EXPECT_TRUE(failsAt(scene, "bounds.max", "missing required field"));
  scene = validScene();
  scene["max_spheres"] = -1;
  EXPECT_TRUE(failsAt(scene, "max_spheres", "expected an integer"));
  scene = validScene();
  scene["rest_speed"] = -1;
  EXPECT_TRUE(failsAt(scene, "rest_speed", "expected a number >= 0"));
  scene = validScene();
  scene["cull_rest_seconds"] = -1;
  EXPECT_TRUE(failsAt(scene, "cull_rest_seconds", "expected a number >= 0"));
  scene = validScene();
  scene["wind"] = {0, "x", 0};
  EXPECT_TRUE(failsAt(scene, "wind", "expected three finite numbers"));
}

TEST(SceneFile, SleepIsABooleanOrAnObject) {
  json scene = validScene();
  SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_FALSE(result.scene->world.sleep.enabled);
  scene["sleep"] = true;
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.scene->world.sleep.enabled);
  EXPECT_FLOAT_EQ(result.scene->world.sleep.speed, drape::SleepDef{}.speed);
  scene["sleep"] = {{"speed", 0.1}, {"seconds", 2}};
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.scene->world.sleep.enabled);
  EXPECT_FLOAT_EQ(result.scene->world.sleep.speed, 0.1f);
  EXPECT_FLOAT_EQ(result.scene->world.sleep.seconds, 2.0f);
  scene["sleep"] = {{"enabled", false}, {"speed", 0.1}};
  result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_FALSE(result.scene->world.sleep.enabled);
}

TEST(SceneFileErrors, SleepIsChecked) {
  json scene = validScene();
  scene["sleep"] = 1;
  EXPECT_TRUE(failsAt(scene, "sleep", "expected true, false or an object {enabled, speed, seconds}, got 1"));
  scene["sleep"] = {{"speed", 0}};
  EXPECT_TRUE(failsAt(scene, "sleep.speed", "expected a speed in m/s in (0, 10000]"));
  scene["sleep"] = {{"seconds", -1}};
  EXPECT_TRUE(failsAt(scene, "sleep.seconds", "expected a number of seconds from 0 to 10000"));
  scene["sleep"] = {{"secs", 1}};
  EXPECT_TRUE(failsAt(scene, "sleep.secs", "unknown field (expected one of: enabled, speed, seconds"));
  scene["sleep"] = {{"enabled", "yes"}};
  EXPECT_TRUE(failsAt(scene, "sleep.enabled", "expected true or false"));
}

TEST(SceneFileErrors, CameraIsChecked) {
  for (const double bad : {0.0, 180.0, -10.0}) {
    json scene = validScene();
    scene["camera"]["fov"] = bad;
    EXPECT_TRUE(failsAt(scene, "camera.fov", "expected an angle in degrees in (0, 180)"));
  }
  json scene = validScene();
  scene["camera"]["target"] = scene["camera"]["position"];
  EXPECT_TRUE(failsAt(scene, "camera.target", "different from camera.position"));
  scene = validScene();
  scene["camera"]["position"] = {0, 1e39, 0};
  EXPECT_TRUE(failsAt(scene, "camera.position", "does not fit in a float"));
}

// ----- cloths -----

TEST(SceneFileErrors, ResolutionMustBeTwoIntegersOfAtLeastTwo) {
  for (const char* bad : {"[1, 30]", "[30, 0]", "[30]", "[2.5, 3]", "\"30x30\"", "[30, 30, 30]"}) {
    json scene = validScene();
    scene["cloths"][0]["resolution"] = json::parse(bad);
    EXPECT_TRUE(failsAt(scene, "cloths[0].resolution", "expected two integers >= 2")) << bad;
  }
}

TEST(SceneFileErrors, TooManyParticlesAreRejected) {
  json scene = validScene();
  scene["cloths"][0]["resolution"] = {2049, 2048};
  scene["cloths"][0]["pinned"] = "none";
  EXPECT_TRUE(failsAt(scene, "cloths[0].resolution", "expected at most 4194304 particles"));
  scene["cloths"][0]["resolution"] = {2, 5000000000LL};
  EXPECT_TRUE(failsAt(scene, "cloths[0].resolution", "expected two integers >= 2"));
}

TEST(SceneFileErrors, AxesMustBeNonZeroAndNotParallel) {
  json scene = validScene();
  scene["cloths"][0]["axis_u"] = {0, 0, 0};
  EXPECT_TRUE(failsAt(scene, "cloths[0].axis_u", "expected a non-zero vector"));
  scene = validScene();
  scene["cloths"][0]["axis_v"] = {0, 0, 0};
  EXPECT_TRUE(failsAt(scene, "cloths[0].axis_v", "expected a non-zero vector"));
  scene = validScene();
  scene["cloths"][0]["axis_v"] = {-2, 0, 0};
  EXPECT_TRUE(failsAt(scene, "cloths[0].axis_v", "not parallel to axis_u"));
  scene = validScene();
  scene["cloths"][0].erase("axis_v");
  scene["cloths"][0]["axis_u"] = {0, 1, 0};  // parallel to the default axis_v [0, -1, 0]
  EXPECT_TRUE(failsAt(scene, "cloths[0].axis_v", "not parallel to axis_u"));
}

TEST(SceneFileErrors, SizeMustBePositive) {
  for (const char* bad : {"[0, 1]", "[1, -2]", "[1]", "[1, \"a\"]"}) {
    json scene = validScene();
    scene["cloths"][0]["size"] = json::parse(bad);
    EXPECT_TRUE(failsAt(scene, "cloths[0].size", "expected two numbers in (0, 10000]")) << bad;
  }
}

TEST(SceneFileErrors, ThicknessAndConstraintParametersAreChecked) {
  json scene = validScene();
  scene["cloths"][0]["thickness"] = -0.01;
  EXPECT_TRUE(failsAt(scene, "cloths[0].thickness", "expected a number >= 0"));
  scene = validScene();
  scene["cloths"][0]["friction"] = -0.5;
  EXPECT_TRUE(failsAt(scene, "cloths[0].friction", "expected a number >= 0"));
  scene = validScene();
  scene["cloths"][0]["static_friction"] = -0.5;
  EXPECT_TRUE(failsAt(scene, "cloths[0].static_friction", "expected a Coulomb coefficient from 0 to 100"));
  for (const double bad : {0.0, 1.5}) {
    scene = validScene();
    scene["cloths"][0]["shear"] = {{"stiffness", bad}};
    EXPECT_TRUE(failsAt(scene, "cloths[0].shear.stiffness", "expected a number in (0, 1]"));
  }
  scene = validScene();
  scene["cloths"][0]["bend"] = {{"compliance", -1}};
  EXPECT_TRUE(failsAt(scene, "cloths[0].bend.compliance", "expected a compliance in m/N from 0 to 1000"));
  scene = validScene();
  scene["cloths"][0]["structural"] = {{"stifness", 1}};
  EXPECT_TRUE(failsAt(scene, "cloths[0].structural.stifness", "unknown field"));
}

TEST(SceneFileErrors, TearThresholdsAreChecked) {
  json scene = validScene();
  scene["cloths"][0]["structural"] = {{"tear_strain", -0.1}};
  EXPECT_TRUE(failsAt(scene, "cloths[0].structural.tear_strain", "expected a relative stretch from 0 to 100"));
  scene["cloths"][0]["structural"] = {{"tear_strain", 101}};
  EXPECT_TRUE(failsAt(scene, "cloths[0].structural.tear_strain", "expected a relative stretch from 0 to 100"));
  scene["cloths"][0]["shear"] = {{"tear_force", -1}};
  scene["cloths"][0].erase("structural");
  EXPECT_TRUE(failsAt(scene, "cloths[0].shear.tear_force", "expected a number >= 0"));
  scene["cloths"][0]["shear"] = {{"tear_force", 5}};  // a rigid family has no force to compare
  EXPECT_TRUE(failsAt(scene, "cloths[0].shear.tear_force", "expected 0 while compliance is 0"));
  scene["cloths"][0]["shear"] = {{"tear_force", 5}, {"compliance", 1e-4}};
  scene["cloths"][0]["bend"] = {{"tear_strain", 0.3}};
  const SceneResult result = parse(scene);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_FLOAT_EQ(result.scene->cloths[0].cloth.shear.tearForce, 5.0f);
  EXPECT_FLOAT_EQ(result.scene->cloths[0].cloth.bend.tearStrain, 0.3f);
  EXPECT_EQ(result.scene->cloths[0].cloth.structural.tearStrain, 0.0f);  // off by default
}

TEST(SceneFileErrors, PinnedParticlesMustBeInsideTheGrid) {
  json scene = validScene();  // resolution [10, 5]
  scene["cloths"][0]["pinned"] = json::parse("[[0, 0], [10, 0]]");
  EXPECT_TRUE(failsAt(scene, "cloths[0].pinned[1]", "expected [i, j] with 0 <= i < 10 and 0 <= j < 5"));
  scene["cloths"][0]["pinned"] = json::parse("[[0, 5]]");
  EXPECT_TRUE(failsAt(scene, "cloths[0].pinned[0]", "0 <= j < 5"));
  scene["cloths"][0]["pinned"] = json::parse("[[-1, 0]]");
  EXPECT_TRUE(failsAt(scene, "cloths[0].pinned[0]", "0 <= i < 10"));
  scene["cloths"][0]["pinned"] = json::parse("[[1, 2], [3]]");
  EXPECT_TRUE(failsAt(scene, "cloths[0].pinned[1]", "expected [i, j]"));
  scene["cloths"][0]["pinned"] = "top";
  EXPECT_TRUE(failsAt(scene, "cloths[0].pinned", "\"first-row\""));
}

// ----- spheres and cannons -----

TEST(SceneFileErrors, FireTimesMustBeNonNegativeAndAscending) {
  json scene = validScene();
  scene["cannons"][0]["fire_at"] = {-1.0};
  EXPECT_TRUE(failsAt(scene, "cannons[0].fire_at[0]", "expected a time >= 0"));
  scene["cannons"][0]["fire_at"] = {0.5, 1.0, 0.75};
  EXPECT_TRUE(failsAt(scene, "cannons[0].fire_at[2]", "expected times in ascending order"));
}

TEST(SceneFileErrors, CannonDirectionMustBeNonZeroAndSpeedNotNegative) {
  json scene = validScene();
  scene["cannons"][0]["direction"] = {0, 0, 0};
  EXPECT_TRUE(failsAt(scene, "cannons[0].direction", "expected a non-zero vector"));
  scene = validScene();
  scene["cannons"][0]["speed"] = -1;
  EXPECT_TRUE(failsAt(scene, "cannons[0].speed", "expected a speed in m/s from 0 to 10000"));
}

TEST(SceneFileErrors, MoreSpheresThanMaxSpheresAreRejected) {
  json scene = validScene();
  scene["max_spheres"] = 1;
  scene["spheres"].push_back({{"name", "second"}, {"position", {1, 3, 0}}});
  EXPECT_TRUE(failsAt(scene, "spheres", "expected at most max_spheres = 1 spheres, got 2"));
}

// ----- names -----

TEST(SceneFileErrors, NamesMustBeNonEmptyWithoutHash) {
  for (const json& bad : {json(""), json("cannon#1"), json(7)}) {
    json scene = validScene();
    scene["cannons"][0]["name"] = bad;
    EXPECT_TRUE(failsAt(scene, "cannons[0].name", "expected a non-empty string without '#'"));
  }
}

TEST(SceneFileErrors, NamesMustBeUniqueAcrossTheScene) {
  json scene = validScene();
  scene["spheres"][0]["name"] = "sheet";
  EXPECT_TRUE(failsAt(scene, "spheres[0].name", "\"sheet\" is also cloths[0].name"));
  scene = validScene();
  scene["cannons"].push_back(scene["cannons"][0]);
  EXPECT_TRUE(failsAt(scene, "cannons[1].name", "\"cannon\" is also cannons[0].name"));
}

// ----- building a world and dumping it -----

TEST(SceneWorld, BuildsEveryObjectInFileOrder) {
  const SceneResult result = parse(validScene());
  ASSERT_TRUE(result.ok()) << result.error;
  const drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  ASSERT_EQ(built.cloths.size(), 1u);
  ASSERT_EQ(built.spheres.size(), 1u);
  ASSERT_EQ(built.cannons.size(), 1u);
  EXPECT_EQ(built.world.clothCount(), 1);
  EXPECT_EQ(built.world.clothCounts(built.cloths[0]).particles, 50);
  EXPECT_TRUE(built.world.isActive(built.spheres[0]));
  EXPECT_EQ(built.world.cannonCount(), 1);
}

TEST(SceneDump, NamesPlacedSpheresAndShotsAndKeepsCulledState) {
  // The shot leaves the small bounds within a few steps; the placed ball stays.
  const SceneResult result = parseScene(R"({
      "timestep": 0.01, "bounds": {"min": [-2, -2, -2], "max": [2, 2, 2]},
      "cloths": [{"name": "sheet", "origin": [-0.5, 1.5, -0.5], "axis_v": [0, 0, 1], "resolution": [4, 3]}],
      "spheres": [{"name": "ball", "position": [0, -1, 0], "radius": 0.1}],
      "cannons": [{"name": "gun", "position": [0, 0, 0], "direction": [1, 0, 0], "speed": 100, "fire_at": [0]}]
    })",
                                        kFile);
  ASSERT_TRUE(result.ok()) << result.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  drape_scene::SphereHistory history(*result.scene, built);
  for (int step = 0; step < 10; ++step) {
    built.world.step();
    history.recordEvents(built.world);
  }
  const json dump = json::parse(drape_scene::dumpText(*result.scene, built, history));
  EXPECT_EQ(dump["steps"], 10);
  EXPECT_NEAR(dump["time"].get<double>(), 0.1, 1e-6);
  ASSERT_EQ(dump["cloths"].size(), 1u);
  EXPECT_EQ(dump["cloths"][0]["name"], "sheet");
  EXPECT_EQ(dump["cloths"][0]["positions"].size(), 12u);
  ASSERT_EQ(dump["spheres"].size(), 2u);
  EXPECT_EQ(dump["spheres"][0]["name"], "ball");
  EXPECT_EQ(dump["spheres"][0]["active"], true);
  EXPECT_EQ(dump["spheres"][1]["name"], "gun#0");
  EXPECT_EQ(dump["spheres"][1]["active"], false);
  EXPECT_GT(dump["spheres"][1]["position"][0].get<double>(), 1.9);  // culled where it crossed the bounds
  EXPECT_FLOAT_EQ(dump["spheres"][1]["radius"].get<float>(), 0.1f);
  EXPECT_FALSE(dump["cloths"][0].contains("wind")) << "a scene without air dumps no wind";
}

// With air, each cloth's entry carries the wind where the cloth is at the end (gusts included).
TEST(SceneDump, AClothInAirHasTheWindWhereItIs) {
  const SceneResult result = parseScene(R"({
      "air": {"wind": [3, 0, 0], "gust": {"amplitude": 0.5, "seed": 2}},
      "cloths": [{"name": "sheet", "origin": [-0.5, 1.5, -0.5], "axis_v": [0, 0, 1], "resolution": [4, 3]}]
    })",
                                        kFile);
  ASSERT_TRUE(result.ok()) << result.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  drape_scene::SphereHistory history(*result.scene, built);
  for (int step = 0; step < 10; ++step) built.world.step();
  const json dump = json::parse(drape_scene::dumpText(*result.scene, built, history));
  const json& wind = dump["cloths"][0]["wind"];
  ASSERT_EQ(wind.size(), 3u);
  const drape::Vec3 dumped{wind[0].get<float>(), wind[1].get<float>(), wind[2].get<float>()};
  EXPECT_NE(dumped, (drape::Vec3{3.0f, 0.0f, 0.0f})) << "gusts blow";
  EXPECT_LE(std::fabs(dumped.x - 3.0f), 1.5f + 1e-5f);  // amplitude x mean speed
}

}  // namespace

// ----- hostile input (issue 10) -----

// A value nested 100,000 deep used to crash the loader (the message printed the value by recursion);
// no scene nests more than a few levels, so depth beyond the limit is refused while parsing.
TEST(SceneFileHostile, DeepNestingIsRefusedWithAMessage) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_TRUE(textFailsWith(R"({"gravity": )" + deep + "}", "test.json: gravity"));
  EXPECT_TRUE(textFailsWith(R"({"gravity": )" + deep + "}", "nested deeper than"));
  EXPECT_TRUE(textFailsWith(R"({"description": )" + deep + "}", "nested deeper than"));
  EXPECT_TRUE(textFailsWith(deep, "nested deeper than"));
  // A long but shallow value is fine to describe.
  std::string wide = "1";
  for (int k = 1; k < 20000; ++k) wide += ",1";
  EXPECT_TRUE(textFailsWith(R"({"gravity": [)" + wide + "]}", "test.json: gravity: expected three finite numbers"));
}

// /dev/zero (or any endless or huge file given by mistake) used to be read until memory ran out.
TEST(SceneFileHostile, AnEndlessFileIsRefusedAfterASizeLimit) {
  const SceneResult result = drape_scene::loadSceneFile("/dev/zero");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error, "/dev/zero: expected a scene file of at most 64 MiB, got a larger one");
}

// Values the float world cannot take: a time step that overflows the sphere grid (it hung the step),
// compliance, masses and radii whose products overflow or vanish in a float.
TEST(SceneFileHostile, ValuesBeyondThePhysicalLimitsAreRefusedNamingTheLimit) {
  const auto breaks = [](const std::string& path, const json& value, const std::string& words) {
    json scene = validScene();
    json* field = &scene;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = path.find('.', start);
      std::string key = path.substr(start, dot - start);
      const std::size_t bracket = key.find('[');
      if (bracket != std::string::npos) {
        const int index = std::stoi(key.substr(bracket + 1));
        field = &(*field)[key.substr(0, bracket)][index];
      } else {
        field = &(*field)[key];
      }
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    *field = value;
    return failsAt(scene, path, words);
  };
  EXPECT_TRUE(breaks("timestep", 1e30, "from 1e-05 to 0.1"));
  EXPECT_TRUE(breaks("timestep", 1e-9, "from 1e-05 to 0.1"));
  EXPECT_TRUE(breaks("cloths[0].structural.compliance", 3e38, "from 0 to 1000"));
  EXPECT_TRUE(breaks("cloths[0].mass", 1e-40, "from 1e-06 to 1e+06"));
  EXPECT_TRUE(breaks("cloths[0].size", json::array({2, 1e30}), "(0, 10000]"));
  EXPECT_TRUE(breaks("spheres[0].radius", 1e30, "(0, 100]"));
  EXPECT_TRUE(breaks("spheres[0].mass", 1e30, "from 1e-06 to 1e+06"));
  EXPECT_TRUE(breaks("spheres[0].velocity", json::array({0, 0, 1e30}), "at most 10000 m/s"));
  EXPECT_TRUE(breaks("cannons[0].speed", 1e30, "from 0 to 10000"));
  EXPECT_TRUE(breaks("cannons[0].radius", 1e30, "(0, 100]"));
  EXPECT_TRUE(breaks("cannons[0].mass", 1e-30, "from 1e-06 to 1e+06"));
  EXPECT_TRUE(breaks("gravity", json::array({0, -1e30, 0}), "at most 1000 m/s^2"));
  EXPECT_TRUE(breaks("wind", json::array({1e30, 0, 0}), "at most 10000 N/m^2"));
  EXPECT_TRUE(breaks("damping", 1e30, "from 0 to 1000"));
  EXPECT_TRUE(breaks("air.wind", json::array({0, 1e30, 0}), "at most 10000 m/s"));
  EXPECT_TRUE(breaks("air.density", 1e30, "from 0 to 10000"));
  EXPECT_TRUE(breaks("air.gust.amplitude", 1e30, "from 0 to 10"));
  EXPECT_TRUE(breaks("air.gust.period", 1e-30, "from 0.001 to 1e+06"));
}

// The words of those messages are the library's limits: a value at a limit loads and one just beyond
// it does not, and the library's own checks agree.
TEST(SceneFileHostile, TheWordsOfTheLimitsAreTheLibrarysLimits) {
  const auto loads = [](const char* key, double value) {
    json scene = validScene();
    scene[key] = value;
    return parse(scene).ok();
  };
  EXPECT_TRUE(loads("timestep", drape::kMaxTimestep));
  EXPECT_FALSE(loads("timestep", drape::kMaxTimestep * 1.001));
  EXPECT_TRUE(loads("timestep", drape::kMinTimestep));
  EXPECT_FALSE(loads("timestep", drape::kMinTimestep * 0.999));
  {
    // A substep is at least kMinSubstep: 10 substeps of the shortest time step, not 11.
    json scene = validScene();
    scene["timestep"] = drape::kMinTimestep;
    scene["substeps"] = 10;
    EXPECT_TRUE(parse(scene).ok()) << parse(scene).error;
    scene["substeps"] = 11;
    const SceneResult refused = parse(scene);
    EXPECT_EQ(refused.error, std::string(kFile) +
                                 ": substeps: expected at most 10 substeps for a timestep of 1e-05 s (a substep, "
                                 "timestep / substeps, is at least 1e-6 s), got 11");
  }
  EXPECT_TRUE(loads("damping", drape::kMaxDamping));
  EXPECT_FALSE(loads("damping", drape::kMaxDamping * 1.001));
  {
    // Air at every limit loads, and the library takes it; a little beyond any one of them does not.
    const auto airLoads = [](const json& air) {
      json scene = validScene();
      scene["air"] = air;
      return parse(scene).ok();
    };
    const json edge = {{"wind", {drape::kMaxSpeed, 0, 0}},
                       {"density", drape::kMaxAirDensity},
                       {"drag_coefficient", drape::kMaxAeroCoefficient},
                       {"lift_coefficient", drape::kMaxAeroCoefficient},
                       {"gust",
                        {{"amplitude", drape::kMaxGustAmplitude},
                         {"length_scale", drape::kMinGustScale},
                         {"period", drape::kMaxGustScale}}}};
    EXPECT_TRUE(airLoads(edge));
    for (const auto& [pointer, value] :
         std::vector<std::pair<std::string, double>>{{"/density", drape::kMaxAirDensity * 1.001},
                                                     {"/drag_coefficient", drape::kMaxAeroCoefficient * 1.001},
                                                     {"/gust/amplitude", drape::kMaxGustAmplitude * 1.001},
                                                     {"/gust/length_scale", drape::kMinGustScale * 0.999},
                                                     {"/gust/period", drape::kMaxGustScale * 1.001}}) {
      json beyond = edge;
      beyond[json::json_pointer(pointer)] = value;
      EXPECT_FALSE(airLoads(beyond)) << pointer;
    }
  }
  json scene = validScene();
  scene["spheres"][0]["mass"] = drape::kMaxMass;
  scene["spheres"][0]["radius"] = drape::kMaxRadius;
  scene["cloths"][0]["mass"] = drape::kMinMass;
  scene["cannons"][0]["speed"] = drape::kMaxSpeed;
  ASSERT_TRUE(parse(scene).ok()) << parse(scene).error;
  drape::WorldDef world;
  world.timestep = drape::kMaxTimestep * 1.001f;
  EXPECT_STRNE(drape::checkWorldDef(world), "");
  drape::SphereDef sphere;
  sphere.radius = drape::kMaxRadius * 1.001f;
  EXPECT_STRNE(drape::checkSphereDef(sphere), "");
  drape::ClothDef cloth;
  cloth.mass = 1e-40f;
  EXPECT_STRNE(drape::checkClothDef(cloth), "");
  cloth.mass = 1.0f;
  cloth.structural.compliance = 3e38f;
  EXPECT_STRNE(drape::checkClothDef(cloth), "");
}
