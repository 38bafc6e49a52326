// Output files are written whole or not at all, and bad output paths are recognised up front.

#include "drape_scene/output_file.h"

#include <gtest/gtest.h>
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

TEST_F(OutputFile, CheckRejectsAReadOnlyDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write into read-only directories";
  fs::permissions(directory_, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string problem = drape_scene::checkOutputPath(path("out.json"));
  fs::permissions(directory_, fs::perms::owner_all);
  EXPECT_NE(problem, "");
}

}  // namespace
