// The drape program, run as a user runs it: exit statuses, messages, statistics lines and dumps.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "program_run.h"
#include "temporary_directory.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSceneDirectory = std::string(DRAPE_SOURCE_DIR) + "/scenes";
const std::string kHanging = kSceneDirectory + "/hanging.json";

using drape::test::ProgramRun;
using drape::test::quoted;
using drape::test::readFile;

void writeFile(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

/// A fresh empty directory per test for scenes and dumps.
class Cli : public drape::test::TemporaryDirectoryTest {
 protected:
  /// Runs `drape <arguments>` (a shell word list), capturing both streams.
  ProgramRun drape(const std::string& arguments) const {
    return drape::test::runShell(quoted(DRAPE_CLI_PATH) + " " + arguments, path("stderr.txt"));
  }

  /// A scene file in the test directory whose cloth resolution is invalid.
  std::string writeInvalidScene() const {
    const std::string scene = path("invalid.json");
    writeFile(scene, R"({"cloths": [{"name": "c", "origin": [0, 0, 0], "resolution": [1, 30]}]})");
    return scene;
  }
};

int countLinesStartingWith(const std::string& text, const std::string& prefix) {
  std::istringstream lines(text);
  int count = 0;
  for (std::string line; std::getline(lines, line);) count += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return count;
}

// ----- command line -----

TEST_F(Cli, HelpExitsWithZero) {
  const ProgramRun help = drape("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("run"), std::string::npos);
  EXPECT_NE(help.out.find("validate"), std::string::npos);
  const ProgramRun runHelp = drape("run --help");
  EXPECT_EQ(runHelp.status, 0);
  EXPECT_NE(runHelp.out.find("--dump"), std::string::npos);
}

TEST_F(Cli, MissingOrUnknownCommandExitsWithTwo) {
  const ProgramRun none = drape("");
  EXPECT_EQ(none.status, 2);
  EXPECT_EQ(none.error.rfind("drape: ", 0), 0u) << none.error;
  const ProgramRun unknown = drape("frobnicate x");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.error.find("unknown command 'frobnicate'"), std::string::npos) << unknown.error;
}

TEST_F(Cli, BadFlagsExitWithTwoAndAMessage) {
  const std::string scene = quoted(kHanging);
  for (const std::string& arguments :
       {"run " + scene + " --bogus", "run " + scene + " --steps", "run " + scene + " --steps 0",
        "run " + scene + " --steps -5", "run " + scene + " --steps abc", "run " + scene + " --steps 1.5",
        "run " + scene + " --seconds 0", "run " + scene + " --seconds x", "run " + scene + " --stats-every 0",
        "run " + scene + " --steps 10 --seconds 1", std::string("run"), std::string("validate")}) {
    const ProgramRun run = drape(arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_EQ(run.error.rfind("drape: ", 0), 0u) << arguments << ": " << run.error;
    EXPECT_EQ(countLinesStartingWith(run.out, "summary:"), 0) << arguments;
  }
}

// ----- validate -----

TEST_F(Cli, ValidateAcceptsEverySceneInTheRepository) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(kSceneDirectory)) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    const ProgramRun run = drape("validate " + quoted(entry.path().string()));
    EXPECT_EQ(run.status, 0) << entry.path() << ": " << run.error;
    EXPECT_NE(run.out.find("valid"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("particles"), std::string::npos) << run.out;
  }
  EXPECT_GE(scenes, 2);
}

TEST_F(Cli, AMeshFileIsASceneOfItsOwnWithItsHighestVerticesPinned) {
  for (const char* mesh : {"cape.obj", "tablecloth.gltf"}) {
    const std::string file = kSceneDirectory + "/meshes/" + mesh;
    const ProgramRun validate = drape("validate " + quoted(file));
    EXPECT_EQ(validate.status, 0) << validate.error;
    EXPECT_NE(validate.out.find("particles"), std::string::npos) << validate.out;
    const ProgramRun run = drape("run " + quoted(file) + " --steps 30");
    EXPECT_EQ(run.status, 0) << run.error;
    EXPECT_EQ(countLinesStartingWith(run.out, "summary:"), 1) << run.out;
  }
  std::ofstream(path("broken.obj")) << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  const ProgramRun broken = drape("validate " + quoted(path("broken.obj")));
  EXPECT_EQ(broken.status, 2);
  EXPECT_EQ(broken.error.rfind("drape: " + path("broken.obj") + ": ", 0), 0u) << broken.error;
}

TEST_F(Cli, BadSceneFileExitsWithTwoAndNamesTheField) {
  const std::string scene = writeInvalidScene();
  for (const char* command : {"validate ", "run "}) {
    const ProgramRun run = drape(command + quoted(scene));
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_EQ(run.error.rfind("drape: " + scene + ": cloths[0].resolution: expected two integers >= 2", 0), 0u)
        << run.error;
  }
  const ProgramRun missing = drape("validate " + quoted(path("missing.json")));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.error.find("cannot read the file"), std::string::npos) << missing.error;
}

// ----- run -----

TEST_F(Cli, RunPrintsStatisticsEveryKStepsAndASummary) {
  const ProgramRun run = drape("run " + quoted(kHanging) + " --steps 120 --stats-every 40");
  ASSERT_EQ(run.status, 0) << run.error;
  EXPECT_EQ(countLinesStartingWith(run.out, "step="), 3) << run.out;
  EXPECT_EQ(countLinesStartingWith(run.out, "summary: steps=120 "), 1) << run.out;
  for (const char* field : {" time=", " spheres=", " objects=", " iterations=", " max_violation=", " step_ms="})
    EXPECT_NE(run.out.find(field), std::string::npos) << field;
}

TEST_F(Cli, SecondsAreRoundedToWholeSteps) {
  const ProgramRun run = drape("run " + quoted(kHanging) + " --seconds 0.5");  // timestep 1/60
  ASSERT_EQ(run.status, 0) << run.error;
  EXPECT_EQ(countLinesStartingWith(run.out, "summary: steps=30 "), 1) << run.out;
}

TEST_F(Cli, DumpIsByteIdenticalAcrossRunsAndHasTheDocumentedStructure) {
  const std::string first = path("first.json");
  const std::string second = path("second.json");
  ASSERT_EQ(drape("run " + quoted(kHanging) + " --steps 120 --dump " + quoted(first)).status, 0);
  ASSERT_EQ(drape("run " + quoted(kHanging) + " --steps 120 --dump " + quoted(second)).status, 0);
  const std::string text = readFile(first);
  EXPECT_EQ(text, readFile(second));
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"first.json", "second.json"}));  // no temporary files

  const json dump = json::parse(text);
  std::vector<std::string> keys;
  for (const auto& item : dump.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"cloths", "spheres", "steps", "time"}));  // json sorts keys
  EXPECT_EQ(text.rfind("{\"time\":", 0), 0u);  // the file keeps the documented order
  EXPECT_EQ(dump["steps"], 120);
  EXPECT_NEAR(dump["time"].get<double>(), 2.0, 1e-4);
  ASSERT_EQ(dump["cloths"].size(), 2u);
  EXPECT_EQ(dump["cloths"][0]["name"], "left");
  EXPECT_EQ(dump["cloths"][1]["name"], "right");
  for (const json& cloth : dump["cloths"]) {
    ASSERT_EQ(cloth["positions"].size(), 900u);
    EXPECT_EQ(cloth["positions"][0].size(), 3u);
  }
  // Top row pinned: particle (i, 0) of "left" stays at origin + i * 2 m / 29 along x.
  EXPECT_NEAR(dump["cloths"][0]["positions"][29][0].get<double>(), -0.25, 1e-5);
  EXPECT_NEAR(dump["cloths"][0]["positions"][29][1].get<double>(), 3.0, 1e-5);
  // Shots at 0.5 (left), 1.0 (right), 1.5 (left) and perhaps 2.0 (right) s, in firing order, each
  // cannon counting its own shots.
  const std::vector<std::string> names = {"left_cannon#0", "right_cannon#0", "left_cannon#1", "right_cannon#1"};
  ASSERT_GE(dump["spheres"].size(), 3u);
  ASSERT_LE(dump["spheres"].size(), names.size());
  for (std::size_t k = 0; k < dump["spheres"].size(); ++k) {
    const json& sphere = dump["spheres"][k];
    EXPECT_EQ(sphere["name"], names[k]);
    EXPECT_EQ(sphere.size(), 6u);
    EXPECT_TRUE(sphere["active"].is_boolean());
    EXPECT_EQ(sphere["position"].size(), 3u);
    EXPECT_EQ(sphere["velocity"].size(), 3u);
    EXPECT_FLOAT_EQ(sphere["radius"].get<float>(), 0.15f);
    EXPECT_FLOAT_EQ(sphere["mass"].get<float>(), 0.25f);
  }
}

// A bad collider field exits with 2 naming it; a scene with a scripted collider runs, and its dump
// has the collider where the oscillation puts it, the same bytes for any thread count.
TEST_F(Cli, CollidersAreCheckedAndTheirScriptedMotionRunsTheSameForEveryThreadCount) {
  const std::string bad = path("bad.json");
  writeFile(bad, R"({"colliders": [{"shape": "box", "half_extents": [1, -1, 1]}]})");
  for (const char* command : {"validate ", "run "}) {
    const ProgramRun run = drape(command + quoted(bad));
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_EQ(run.error.rfind("drape: " + bad + ": colliders[0].half_extents: expected three half sides", 0), 0u)
        << run.error;
  }
  const std::string rail = kSceneDirectory + "/rail.json";
  const ProgramRun validate = drape("validate " + quoted(rail));
  ASSERT_EQ(validate.status, 0) << validate.error;
  EXPECT_NE(validate.out.find("colliders: 2 (1 moved by the scene)"), std::string::npos) << validate.out;
  ASSERT_EQ(drape("run " + quoted(rail) + " --steps 45 --threads 1 --dump " + quoted(path("one.json"))).status, 0);
  ASSERT_EQ(drape("run " + quoted(rail) + " --steps 45 --threads 2 --dump " + quoted(path("two.json"))).status, 0);
  EXPECT_EQ(readFile(path("one.json")), readFile(path("two.json")));
  const json dump = json::parse(readFile(path("one.json")));
  ASSERT_EQ(dump["colliders"].size(), 2u);
  EXPECT_EQ(dump["colliders"][1]["name"], "pole");
  // 45 steps of 1/60 s is a quarter of the pole's 3 s period: at its farthest, 0.7 m along +z.
  EXPECT_NEAR(dump["colliders"][1]["position"][2].get<double>(), -0.95 + 0.7, 1e-4);
}

// A bad "attach_to" exits with 2 naming it; the cape attached to its walking character runs to the
// same bytes for any thread count, its collar carried along.
TEST_F(Cli, AttachmentsAreCheckedAndACapeOnAMovingCharacterRunsTheSameForEveryThreadCount) {
  const std::string bad = path("bad.json");
  writeFile(bad, R"({"cloths": [{"name": "c", "origin": [0, 2, 0], "pinned": "corners", "attach_to": "rail"}],
      "colliders": [{"name": "pole", "shape": "sphere", "radius": 0.1}]})");
  for (const char* command : {"validate ", "run "}) {
    const ProgramRun run = drape(command + quoted(bad));
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_EQ(run.error.rfind("drape: " + bad + ": cloths[0].attach_to: expected the name of a collider", 0), 0u)
        << run.error;
  }
  const std::string cape = kSceneDirectory + "/cape_capsule.json";
  ASSERT_EQ(drape("validate " + quoted(cape)).status, 0);
  ASSERT_EQ(drape("run " + quoted(cape) + " --steps 40 --threads 1 --dump " + quoted(path("one.json"))).status, 0);
  ASSERT_EQ(drape("run " + quoted(cape) + " --steps 40 --threads 2 --dump " + quoted(path("two.json"))).status, 0);
  EXPECT_EQ(readFile(path("one.json")), readFile(path("two.json")));
}

TEST_F(Cli, ThreadCountChangesNothingButTheTime) {
  // 200 x 200 particles: large enough to be split between threads (a seed cloth is not).
  const std::string scene = path("large.json");
  writeFile(scene, R"({"ground": {}, "iterations": 4,
      "cloths": [{"name": "c", "origin": [-2, 4, 0], "size": [4, 4], "resolution": [200, 200],
                  "pinned": "first-row-ends"}],
      "cannons": [{"name": "k", "position": [0, 2, 4], "direction": [0, 0.2, -1], "fire_at": [0]}]})");
  const ProgramRun one = drape("run " + quoted(scene) + " --steps 20 --threads 1 --dump " + quoted(path("one.json")));
  const ProgramRun two = drape("run " + quoted(scene) + " --steps 20 --threads 2 --dump " + quoted(path("two.json")));
  ASSERT_EQ(one.status, 0) << one.error;
  ASSERT_EQ(two.status, 0) << two.error;
  EXPECT_NE(one.out.find("threads=1"), std::string::npos) << one.out;
  EXPECT_NE(two.out.find("threads=2"), std::string::npos) << two.out;
  EXPECT_EQ(readFile(path("one.json")), readFile(path("two.json")));
  for (const char* bad : {"-1", "65", "two"}) {
    const ProgramRun run = drape("run " + quoted(kHanging) + " --steps 1 --threads " + bad);
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_NE(run.error.find("--threads"), std::string::npos) << run.error;
  }
}

TEST_F(Cli, NoDumpIsWrittenForAnInvalidScene) {
  const std::string scene = writeInvalidScene();
  const ProgramRun run = drape("run " + quoted(scene) + " --dump " + quoted(path("out.json")));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"invalid.json"}));
}

TEST_F(Cli, UnusableDumpPathFailsBeforeSimulating) {
  // A pipe stands in for /dev/full (a node that a rename would replace), and a file of mode 0444.
  const std::string pipe = path("pipe");
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0644), 0);
  const std::string readOnly = path("kept.json");
  writeFile(readOnly, "kept");
  fs::permissions(readOnly, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  for (const std::string& target : {pipe, readOnly}) {
    const ProgramRun run = drape("run " + quoted(kHanging) + " --steps 5 --dump " + quoted(target));
    EXPECT_EQ(run.status, 2) << target;
    EXPECT_NE(run.error.find("drape: --dump: cannot write " + target), std::string::npos) << run.error;
    EXPECT_EQ(countLinesStartingWith(run.out, "summary:"), 0) << run.out;
  }
  EXPECT_TRUE(fs::is_fifo(pipe));
  EXPECT_EQ(readFile(readOnly), "kept");
  fs::remove(pipe);
  fs::remove(readOnly);
  for (const std::string& target : {path("missing/out.json"), directory_.string()}) {
    const ProgramRun run = drape("run " + quoted(kHanging) + " --steps 5 --dump " + quoted(target));
    EXPECT_EQ(run.status, 2) << target;
    EXPECT_NE(run.error.find("drape: --dump: "), std::string::npos) << run.error;
    EXPECT_EQ(countLinesStartingWith(run.out, "summary:"), 0) << run.out;
    EXPECT_TRUE(filesInDirectory().empty());
  }
}

TEST_F(Cli, NonFiniteStateExitsWithOneAndWritesNoDump) {
  // A cloth 3e38 m under the ground: lifted in one substep, it leaves with a velocity that overflows the
  // next positions.
  const std::string scene = path("explode.json");
  writeFile(scene, R"({"ground": {},
                      "cloths": [{"name": "c", "origin": [0, -3e38, 0], "resolution": [4, 4]}]})");
  const std::string dump = path("out.json");
  const ProgramRun run = drape("run " + quoted(scene) + " --steps 1000 --dump " + quoted(dump));
  EXPECT_EQ(run.status, 1) << run.out << run.error;
  EXPECT_NE(run.error.find("non-finite"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find("step "), std::string::npos) << run.error;
  EXPECT_FALSE(fs::exists(dump));
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"explode.json"}));
}

}  // namespace
