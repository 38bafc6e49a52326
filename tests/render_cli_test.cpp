// `drape render` as a user runs it: PNG, PNG frames and MP4 outputs, and bad input (exit status 2, a
// message naming the field, nothing written).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "drape_render/image.h"
#include "program_run.h"
#include "temporary_directory.h"

// Mesa's GL driver keeps allocations until exit; the program under test runs with the same option.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

namespace fs = std::filesystem;
using drape::test::ProgramRun;
using drape::test::quoted;

const std::string kHanging = std::string(DRAPE_SOURCE_DIR) + "/scenes/hanging.json";

class RenderCli : public drape::test::TemporaryDirectoryTest {
 protected:
  ProgramRun render(const std::string& arguments) const {
    return drape::test::runShell("ASAN_OPTIONS=detect_leaks=0 " + quoted(DRAPE_CLI_PATH) + " render " + arguments,
                                 path("stderr.txt"));
  }

  std::string writeScene(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
};

TEST_F(RenderCli, PngIsTheLastFrameAtTheRequestedSize) {
  const ProgramRun run = render(quoted(kHanging) + " --frames 3 --size 96x54 --out " + quoted(path("last.png")));
  ASSERT_EQ(run.status, 0) << run.error;
  EXPECT_NE(run.out.find("render: 3 frames 96x54"), std::string::npos) << run.out;
  drape_render::Image image;
  std::string error;
  ASSERT_TRUE(drape_render::readImageFile(path("last.png"), image, error)) << error;
  EXPECT_EQ(image.width, 96);
  EXPECT_EQ(image.height, 54);
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"last.png"})) << "no temporary file is left";
}

TEST_F(RenderCli, DirectoryGetsOneNumberedPngPerFrame) {
  const ProgramRun run = render(quoted(kHanging) + " --frames 4 --size 32x32 --out " + quoted(path("frames") + "/"));
  ASSERT_EQ(run.status, 0) << run.error;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(path("frames"))) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png", "frame_00003.png"}));
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"frames"}));
}

TEST_F(RenderCli, Mp4IsAnH264VideoWithOneFramePerStep) {
  const ProgramRun run = render(quoted(kHanging) + " --frames 12 --size 64x36 --out " + quoted(path("clip.mp4")));
  ASSERT_EQ(run.status, 0) << run.error;
  const std::string video = drape::test::readFile(path("clip.mp4"));
  ASSERT_GT(video.size(), 100u);
  EXPECT_EQ(video.substr(4, 4), "ftyp") << "an MP4 container";
  const ProgramRun probe = drape::test::runShell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,width,height,nb_read_frames "
      "-of csv=p=0 " +
          quoted(path("clip.mp4")),
      path("probe.txt"));
  EXPECT_EQ(probe.out, "h264,64,36,12\n") << probe.error;
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"clip.mp4"}));
}

TEST_F(RenderCli, BadSizeExitsWithTwo) {
  for (const char* size : {"0x0", "640", "640x", "x480", "-640x480", "640x480x2", "99999x99999", "abc"}) {
    const ProgramRun run = render(quoted(kHanging) + " --size " + size + " --out " + quoted(path("x.png")));
    EXPECT_EQ(run.status, 2) << size;
    EXPECT_NE(run.error.find("--size"), std::string::npos) << size << ": " << run.error;
  }
  EXPECT_TRUE(filesInDirectory().empty());
}

TEST_F(RenderCli, UnwritableOrUnknownOutputExitsWithTwoBeforeRendering) {
  fs::create_directory(path("full"));
  std::ofstream(path("full/old.png")) << "x";
  for (const std::string& out : {path("missing/x.png"), path("x.gif"), path("full") + "/", std::string("''")}) {
    const ProgramRun run = render(quoted(kHanging) + " --frames 2 --out " + (out == "''" ? out : quoted(out)));
    EXPECT_EQ(run.status, 2) << out;
    EXPECT_NE(run.error.find("drape: --out: "), std::string::npos) << out << ": " << run.error;
    EXPECT_EQ(run.out.find("render:"), std::string::npos) << "nothing was rendered";
  }
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"full"}));
}

TEST_F(RenderCli, BadCameraExitsWithTwoAndNamesTheField) {
  const std::string scene = writeScene("camera.json", R"({"camera": {"position": [0, 1, 5], "target": [0, 1, 5]}})");
  const ProgramRun same = render(quoted(scene) + " --out " + quoted(path("x.png")));
  EXPECT_EQ(same.status, 2);
  EXPECT_NE(same.error.find("camera.target"), std::string::npos) << same.error;
  const std::string fov =
      writeScene("fov.json", R"({"camera": {"position": [0, 1, 5], "target": [0, 1, 0], "fov": 180}})");
  const ProgramRun wide = render(quoted(fov) + " --out " + quoted(path("x.png")));
  EXPECT_EQ(wide.status, 2);
  EXPECT_NE(wide.error.find("camera.fov"), std::string::npos) << wide.error;
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"camera.json", "fov.json"}));
}

TEST_F(RenderCli, NonFiniteStateExitsWithOneAndLeavesNothing) {
  const std::string scene = writeScene("explode.json", R"({"ground": {},
      "cloths": [{"name": "c", "origin": [0, -3e38, 0], "resolution": [4, 4]}]})");
  const ProgramRun run = render(quoted(scene) + " --frames 400 --size 32x32 --out " + quoted(path("out.mp4")));
  EXPECT_EQ(run.status, 1) << run.error;
  EXPECT_NE(run.error.find("non-finite"), std::string::npos) << run.error;
  EXPECT_EQ(filesInDirectory(), (std::vector<std::string>{"explode.json"}));
}

TEST_F(RenderCli, SceneWithoutCameraIsFramedAutomatically) {
  const std::string scene = writeScene("plain.json", R"({"ground": {},
      "cloths": [{"name": "c", "origin": [-1, 2, 0], "size": [2, 2], "resolution": [8, 8], "pinned": "first-row"}]})");
  const ProgramRun run = render(quoted(scene) + " --frames 1 --size 64x36 --out " + quoted(path("x.png")));
  EXPECT_EQ(run.status, 0) << run.error;
}

TEST_F(RenderCli, ACheckerPatternIsDrawnOverTheClothAndABadOneExitsWithTwo) {
  // A crimson curtain filling most of the picture, plain and with a 4 x 4 checker.
  const std::string cloth = R"("name": "c", "origin": [-1, 2.5, 0], "size": [2, 2], "resolution": [9, 9])";
  const std::string camera = R"("camera": {"position": [0, 1.5, -3.5], "target": [0, 1.5, 0]})";
  const std::string plain = writeScene("plain.json", "{" + camera + R"(, "cloths": [{)" + cloth + "}]}");
  const std::string checker =
      writeScene("checker.json", "{" + camera + R"(, "cloths": [{)" + cloth + R"(, "pattern": "checker",
      "checker_squares": 4}]})");
  auto paleShare = [&](const std::string& scene, const std::string& out) {
    const ProgramRun run = render(quoted(scene) + " --frames 1 --size 96x96 --out " + quoted(path(out)));
    EXPECT_EQ(run.status, 0) << run.error;
    drape_render::Image image;
    std::string error;
    EXPECT_TRUE(drape_render::readImageFile(path(out), image, error)) << error;
    int pale = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        // Crimson paled towards cream: red high, green at least half of it, blue below red (not sky).
        const std::uint8_t* p = image.at(x, y);
        pale += p[0] > 100 && p[1] > 0.5 * p[0] && p[2] < 0.9 * p[0];
      }
    }
    return double(pale) / (image.width * image.height);
  };
  EXPECT_LT(paleShare(plain, "plain.png"), 0.01);
  EXPECT_GT(paleShare(checker, "checker.png"), 0.15) << "half the cloth's squares are pale";
  const std::string bad = writeScene("bad.json", R"({"cloths": [{)" + cloth + R"(, "pattern": "checkers"}]})");
  const ProgramRun run = render(quoted(bad) + " --out " + quoted(path("x.png")));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.error.find(R"(bad.json: cloths[0].pattern: expected "plain" or "checker", got "checkers")"),
            std::string::npos)
      << run.error;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

}  // namespace
