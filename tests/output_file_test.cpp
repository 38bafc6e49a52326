// Output files are written whole or not at all, and bad output paths are recognised up front.

#include "drape_scene/output_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

/// A fresh empty directory per test, removed afterwards.
class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() / ("drape_output_file_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::string path(const std::string& name) const { return (directory_ / name).string(); }
  std::size_t fileCount() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(directory_), fs::directory_iterator()));
  }
  static std::string contents(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path directory_;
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
