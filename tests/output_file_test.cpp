// Output files are written whole or not at all, and bad output paths are recognised up front.

#include "drape_scene/output_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "temporary_directory.h"

namespace {

namespace fs = std::filesystem;

class OutputFile : public drape::test::TemporaryDirectoryTest {
 protected:
  std::size_t fileCount() const { return filesInDirectory().size(); }
  static std::string contents(const std::string& file) { return drape::test::readFile(file); }
};

TEST_F(OutputFile, WritesTheTextAndLeavesNoTemporaryFile) {
  EXPECT_EQ(drape_scene::writeFileAtomically(path("out.json"), "{\"a\": 1}\n"), "");
  EXPECT_EQ(contents(path("out.json")), "{\"a\": 1}\n");
  EXPECT_EQ(fileCount(), 1u);
}

TEST_F(OutputFile, ReplacesAnExistingFileWhole) {
  ASSERT_EQ(drape_scene::writeFileAtomically(path("out.json"), std::string(10000, 'x')), "");
  ASSERT_EQ(drape_scene::writeFileAtomically(path("out.json"), "short"), "");
  EXPECT_EQ(contents(path("out.json")), "short");
  EXPECT_EQ(fileCount(), 1u);
}

TEST_F(OutputFile, MissingDirectoryFailsAndCreatesNothing) {
  const std::string target = path("missing/out.json");
  EXPECT_NE(drape_scene::writeFileAtomically(target, "text"), "");
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(fileCount(), 0u);
}

TEST_F(OutputFile, CheckAcceptsAWritableDirectoryAndLeavesNothingBehind) {
  EXPECT_EQ(drape_scene::checkOutputPath(path("out.json")), "");
  EXPECT_EQ(fileCount(), 0u);
}

TEST_F(OutputFile, CheckRejectsMissingDirectoriesDirectoriesAndEmptyPaths) {
  EXPECT_NE(drape_scene::checkOutputPath(path("missing/out.json")), "");
  EXPECT_NE(drape_scene::checkOutputPath(directory_.string()), "");
  EXPECT_NE(drape_scene::checkOutputPath(""), "");
  EXPECT_EQ(fileCount(), 0u);
}

// As root, --dump /dev/full renamed a regular file over the device node, and --dump onto a file of
// mode 0444 replaced it: a path that exists and is not a writable regular file is refused, by the
// check up front and by the write itself, and left as it was. (A pipe stands in for the device: if
// this ever regressed, the test would replace a pipe of its own, not /dev/full.)
TEST_F(OutputFile, ADeviceOrPipeAndAReadOnlyFileAreRefusedAndLeftAsTheyWere) {
  const std::string pipe = path("pipe");
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0644), 0);
  EXPECT_EQ(drape_scene::checkOutputPath(pipe), "cannot write " + pipe + ": it is not a regular file");
  EXPECT_EQ(drape_scene::writeFileAtomically(pipe, "text"), "cannot write " + pipe + ": it is not a regular file");
  EXPECT_TRUE(fs::is_fifo(pipe));
  EXPECT_EQ(drape_scene::checkOutputPath("/dev/full"), "cannot write /dev/full: it is not a regular file");

  const std::string readOnly = path("kept.json");
  ASSERT_EQ(drape_scene::writeFileAtomically(readOnly, "kept"), "");
  fs::permissions(readOnly, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  EXPECT_EQ(drape_scene::checkOutputPath(readOnly), "cannot write " + readOnly + ": it is read-only");
  EXPECT_EQ(drape_scene::writeFileAtomically(readOnly, "new"), "cannot write " + readOnly + ": it is read-only");
  EXPECT_EQ(contents(readOnly), "kept");
  EXPECT_EQ(fileCount(), 2u);
}

TEST_F(OutputFile, CheckRejectsAReadOnlyDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write into read-only directories";
  fs::permissions(directory_, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string problem = drape_scene::checkOutputPath(path("out.json"));
  fs::permissions(directory_, fs::perms::owner_all);
  EXPECT_NE(problem, "");
}

}  // namespace
