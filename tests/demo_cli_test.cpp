// `drape demo` as a user runs it, where no window is needed: bad input exits with 2 before a window
// opens, and with no display the scene is rendered to a video instead.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "program_run.h"
#include "temporary_directory.h"

namespace {

namespace fs = std::filesystem;
using drape::test::ProgramRun;
using drape::test::quoted;

const std::string kSceneDirectory = std::string(DRAPE_SOURCE_DIR) + "/scenes";
const std::string kHanging = kSceneDirectory + "/hanging.json";

class DemoCli : public drape::test::TemporaryDirectoryTest {
 protected:
  /// Runs `<prefix> drape demo <arguments>` in the test directory. Mesa's GL drivers leak at exit,
  /// which AddressSanitizer would report as a failure.
  ProgramRun demo(const std::string& arguments, const std::string& prefix = "") const {
    return drape::test::runShell("cd " + quoted(directory_.string()) + " && ASAN_OPTIONS=detect_leaks=0 " + prefix +
                                     " " + quoted(DRAPE_CLI_PATH) + " demo " + arguments,
                                 path("stderr.txt"));
  }
};

TEST_F(DemoCli, HelpListsTheOptions) {
  const ProgramRun help = demo("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* option :
       {"--frames", "--autofire", "--steps-per-frame", "--dump", "--size", "--no-vsync", "--report-fps"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

TEST_F(DemoCli, AMissingSceneExitsWithTwoAndNamesTheFile) {
  const ProgramRun run = demo(quoted(kSceneDirectory + "/does-not-exist.json") + " --frames 1");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.error.rfind("drape: ", 0), 0u) << run.error;
  EXPECT_NE(run.error.find("does-not-exist.json"), std::string::npos) << run.error;
}

TEST_F(DemoCli, AnInvalidSceneExitsWithTwoAndNamesTheField) {
  const std::string scene = path("invalid.json");
  std::FILE* file = std::fopen(scene.c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fputs(R"({"cloths": [{"name": "c", "origin": [0, 0, 0], "resolution": [1, 30]}]})", file);
  std::fclose(file);
  const ProgramRun run = demo(quoted(scene) + " --frames 1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.error.find("cloths[0].resolution"), std::string::npos) << run.error;
}

TEST_F(DemoCli, BadOptionsExitWithTwoAndAMessage) {
  const std::string scene = quoted(kHanging);
  for (const std::string& arguments :
       {scene + " --size 0x0", scene + " --size 1280", scene + " --size axb", scene + " --size 1280x720x3",
        scene + " --frames 0", scene + " --frames abc", scene + " --frames -3", scene + " --autofire 0",
        scene + " --autofire x", scene + " --steps-per-frame 0", scene + " --steps-per-frame 1.5", scene + " --bogus",
        scene + " --dump " + quoted(path("no/such/dir/out.json")), scene + " " + scene}) {
    const ProgramRun run = demo(arguments);
    EXPECT_EQ(run.status, 2) << arguments << ": " << run.error;
    EXPECT_EQ(run.error.rfind("drape: ", 0), 0u) << arguments << ": " << run.error;
  }
}

TEST_F(DemoCli, WithoutADisplayTheSceneIsRenderedToAVideo) {
  const ProgramRun run = demo(quoted(kHanging) + " --frames 3 --size 320x180", "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(run.status, 0) << run.error;
  EXPECT_NE(run.error.find("no display"), std::string::npos) << run.error;
  EXPECT_TRUE(fs::exists(path("drape-demo.mp4"))) << run.error;
}

}  // namespace
