// The demo's scene menu: every *.json of the scenes directory, sorted; matching paths as files.

#include "scene_list.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "temporary_directory.h"

namespace {

namespace fs = std::filesystem;
using drape_demo::findScene;
using drape_demo::listScenes;
using drape_demo::sceneLabel;

class SceneList : public drape::test::TemporaryDirectoryTest {
 protected:
  void touch(const std::string& name) const { std::ofstream(path(name)) << "{}"; }
};

TEST_F(SceneList, ListsJsonFilesSortedByName) {
  touch("net.json");
  touch("b.json");
  touch("hanging.json");
  touch("notes.txt");
  touch("json");
  fs::create_directory(path("folder.json"));  // a directory is not a scene
  const std::vector<std::string> scenes = listScenes(directory_);
  ASSERT_EQ(scenes.size(), 3u);
  EXPECT_EQ(fs::path(scenes[0]).filename(), "b.json");
  EXPECT_EQ(fs::path(scenes[1]).filename(), "hanging.json");
  EXPECT_EQ(fs::path(scenes[2]).filename(), "net.json");
  EXPECT_EQ(fs::path(scenes[1]), directory_ / "hanging.json");
}

TEST_F(SceneList, AMissingDirectoryIsAnEmptyList) {
  EXPECT_TRUE(listScenes(directory_ / "absent").empty());
  EXPECT_TRUE(listScenes(directory_).empty());
}

TEST_F(SceneList, FindsASceneByAnyPathToTheSameFile) {
  touch("a.json");
  touch("b.json");
  const std::vector<std::string> scenes = listScenes(directory_);
  EXPECT_EQ(findScene(scenes, path("b.json")), 1);
  EXPECT_EQ(findScene(scenes, (directory_ / "." / "a.json").string()), 0);
  EXPECT_EQ(findScene(scenes, path("c.json")), -1);
}

TEST(SceneListLabels, LabelIsTheFileNameWithoutExtension) {
  EXPECT_EQ(sceneLabel("scenes/hanging.json"), "hanging");
  EXPECT_EQ(sceneLabel("/x/y/net.json"), "net");
}

TEST(SceneListRepository, TheSeedScenesAreListed) {
  const std::vector<std::string> scenes = listScenes(fs::path(DRAPE_SOURCE_DIR) / "scenes");
  EXPECT_GE(findScene(scenes, std::string(DRAPE_SOURCE_DIR) + "/scenes/hanging.json"), 0);
  EXPECT_GE(findScene(scenes, std::string(DRAPE_SOURCE_DIR) + "/scenes/net.json"), 0);
}

// The menu offers a scene for each capability the repository has one for, the cape on a moving
// character and the self-colliding pile among them.
TEST(SceneListRepository, TheCapabilityScenesAreListed) {
  const std::vector<std::string> scenes = listScenes(fs::path(DRAPE_SOURCE_DIR) / "scenes");
  for (const char* name : {"cape.json", "cape_capsule.json", "flag.json", "flag_pole.json", "pile.json",
                           "curtains.json", "rail.json", "tablecloth.json"})
    EXPECT_GE(findScene(scenes, std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name), 0) << name;
}

}  // namespace
