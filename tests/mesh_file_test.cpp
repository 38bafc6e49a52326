// Mesh files (mesh/): OBJ and glTF read into positions, triangles, corner UVs and pin weights; bad or
// hostile files refused with the file and what is wrong. And "mesh" cloths in scene files: the file
// found beside the scene, transformed, pinned by indices, a box or the file's weights, every mistake
// named by its field.

#include "drape_mesh/mesh_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "temporary_directory.h"

namespace drape {
namespace {

using drape_mesh::loadMeshFile;
using drape_mesh::MeshLoad;
using json = nlohmann::json;

const std::string kSceneDirectory = std::string(DRAPE_SOURCE_DIR) + "/scenes";

class MeshFile : public test::TemporaryDirectoryTest {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  // A unit square of two triangles as a glTF document, with its buffer inline; change() edits it.
  std::string writeGltf(const std::string& name, const std::function<void(json&)>& change = {}) {
    const float positions[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
    const float pins[] = {1, 0, 0, 1};
    std::string bytes(reinterpret_cast<const char*>(positions), sizeof positions);
    bytes.append(reinterpret_cast<const char*>(indices), sizeof indices);
    bytes.append(reinterpret_cast<const char*>(pins), sizeof pins);
    json document = json::parse(R"({
      "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0, "translation": [0, 2, 0]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "_PIN": 2}, "indices": 1}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "SCALAR"}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                      {"buffer": 0, "byteOffset": 48, "byteLength": 12},
                      {"buffer": 0, "byteOffset": 60, "byteLength": 16}]})");
    document["buffers"] =
        json::array({{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}});
    if (change) change(document);
    return write(name, document.dump());
  }
  static std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t k = 0; k < bytes.size(); k += 3) {
      std::uint32_t word = static_cast<std::uint8_t>(bytes[k]) << 16;
      if (k + 1 < bytes.size()) word |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[k + 1])) << 8;
      if (k + 2 < bytes.size()) word |= static_cast<std::uint8_t>(bytes[k + 2]);
      out += digits[(word >> 18) & 63];
      out += digits[(word >> 12) & 63];
      out += k + 1 < bytes.size() ? digits[(word >> 6) & 63] : '=';
      out += k + 2 < bytes.size() ? digits[word & 63] : '=';
    }
    return out;
  }
  // The error of loading a file, which must name it.
  std::string errorOf(const std::string& file) {
    const MeshLoad load = loadMeshFile(file);
    EXPECT_FALSE(load.ok()) << file;
    EXPECT_EQ(load.error.rfind(file + ": ", 0), 0u) << load.error;
    return load.error;
  }
};

TEST_F(MeshFile, AnObjGivesItsVerticesInOrderPolygonsFannedAndCornerUvs) {
  const std::string file = write("quad.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                                 "f 1/1 2/2 3/3 4/4\nf 2/2 5/5 3/3\n");
  const MeshLoad load = loadMeshFile(file);
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.mesh->positions.size(), 5u);
  EXPECT_EQ(load.mesh->positions[4], (Vec3{2, 0, 0}));
  EXPECT_EQ(load.mesh->triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
  ASSERT_EQ(load.mesh->cornerUvs.size(), 18u);
  EXPECT_EQ(load.mesh->cornerUvs[14], 0.5f);  // corner 2 of triangle 2 is vertex 5, vt 5
  EXPECT_TRUE(load.mesh->pinWeights.empty());
}

TEST_F(MeshFile, AGltfGivesItsNodesTransformAndItsPinWeights) {
  const MeshLoad load = loadMeshFile(writeGltf("square.gltf"));
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.mesh->positions.size(), 4u);
  EXPECT_EQ(load.mesh->positions[2], (Vec3{1, 3, 0}));  // translated by the node
  EXPECT_EQ(load.mesh->triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(load.mesh->pinWeights, (std::vector<float>{1, 0, 0, 1}));
  EXPECT_TRUE(load.mesh->cornerUvs.empty());
  // The shipped tablecloth: 1 + 3 * 24 * 25 vertices, UVs, pins over the table top.
  const MeshLoad table = loadMeshFile(kSceneDirectory + "/meshes/tablecloth.gltf");
  ASSERT_TRUE(table.ok()) << table.error;
  EXPECT_EQ(table.mesh->positions.size(), 1801u);
  EXPECT_EQ(table.mesh->cornerUvs.size(), table.mesh->triangles.size() * 2);
  EXPECT_GT(std::count(table.mesh->pinWeights.begin(), table.mesh->pinWeights.end(), 1.0f), 100);
}

TEST_F(MeshFile, BadAndHostileFilesAreRefusedNamingTheFileAndWhatIsWrong) {
  EXPECT_NE(errorOf(path("missing.obj")).find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(directory_.string()).find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(write("mesh.stl", "solid")).find(".obj, .gltf or .glb"), std::string::npos);
  EXPECT_NE(errorOf(write("far.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n")).find("vertex"), std::string::npos);
  EXPECT_NE(errorOf(write("none.obj", "v 0 0 0\nv 1 0 0\n")).find("no triangle"), std::string::npos);
  EXPECT_NE(errorOf(write("nan.obj", "v 0 0 1e39\nv 1 0 0\nv 1 1 0\nf 1 2 3\n")).find("finite"), std::string::npos);
  EXPECT_NE(errorOf(write("junk.gltf", "{ not json")).find("glTF"), std::string::npos);
  EXPECT_NE(errorOf(write("junk.glb", std::string(64, '\x01'))).find("glTF"), std::string::npos);
  // An accessor longer than its buffer, an index past the vertices, a node that is its own child.
  EXPECT_NE(errorOf(writeGltf("long.gltf", [](json& d) { d["accessors"][0]["count"] = 1000000; })).find("past the end"),
            std::string::npos);
  EXPECT_NE(errorOf(writeGltf("view.gltf", [](json& d) { d["bufferViews"][0]["byteLength"] = 1 << 30; }))
                .find("past the end"),
            std::string::npos);
  EXPECT_NE(errorOf(writeGltf("cycle.gltf", [](json& d) { d["nodes"][0]["children"] = {0}; })).find("twice"),
            std::string::npos);
  EXPECT_NE(errorOf(writeGltf("index.gltf", [](json& d) { d["accessors"][0]["count"] = 2; })).find("vertex"),
            std::string::npos);
}

// ----- mesh cloths in scene files -----

class MeshScene : public MeshFile {
 protected:
  drape_scene::SceneResult load(const json& cloth) {
    const json scene = {{"cloths", {cloth}}};
    return drape_scene::loadSceneFile(write("scene.json", scene.dump()));
  }
};

TEST_F(MeshScene, AMeshClothIsFoundBesideTheSceneTransformedAndPinnedByABox) {
  write("flag.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto result = load({{"name", "flag"},
                            {"mesh", "flag.obj"},
                            {"transform", {{"translation", {0, 2, 0}}, {"rotation", {0, 90, 0}}, {"scale", 2}}},
                            {"pinned", {{"box", {{"min", {-0.1, 3.9, -3}}, {"max", {0.1, 4.1, 3}}}}}},
                            {"mass", 0.5}});
  ASSERT_TRUE(result.ok()) << result.error;
  const drape_scene::NamedCloth& cloth = result.scene->cloths[0];
  ASSERT_TRUE(cloth.mesh);
  const MeshClothDef& def = cloth.mesh->def;
  // (1, 1, 0) scaled by 2, turned 90 degrees about y (x goes to -z), lifted by 2: (0, 4, -2).
  EXPECT_NEAR(def.positions[2].x, 0.0f, 1e-6f);
  EXPECT_NEAR(def.positions[2].y, 4.0f, 1e-6f);
  EXPECT_NEAR(def.positions[2].z, -2.0f, 1e-6f);
  EXPECT_EQ(def.pinned, (std::vector<std::uint32_t>{2, 3}));  // the top edge
  EXPECT_EQ(def.mass, 0.5f);
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  for (int s = 0; s < 30; ++s) built.world.step();
  const ClothView view = built.world.cloth(built.cloths[0]);
  EXPECT_EQ(view.y[view.vertexParticle[3]], 4.0f);  // pinned
  EXPECT_LT(view.y[view.vertexParticle[0]], 2.5f);  // hangs below its pins
}

TEST_F(MeshScene, BendModelChoosesLinksOrDihedralAngles) {
  write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto links = load({{"name", "c"}, {"mesh", "quad.obj"}});
  const auto dihedral = load({{"name", "c"}, {"mesh", "quad.obj"}, {"bend_model", "dihedral"}});
  ASSERT_TRUE(links.ok() && dihedral.ok()) << links.error << dihedral.error;
  EXPECT_EQ(links.scene->cloths[0].mesh->def.bendModel, BendModel::Links);
  EXPECT_EQ(dihedral.scene->cloths[0].mesh->def.bendModel, BendModel::Dihedral);
  // The quad's one shared edge (its diagonal) is one hinge.
  drape_scene::SceneWorld built = drape_scene::buildWorld(*dihedral.scene);
  EXPECT_EQ(built.world.clothCounts(built.cloths[0]).constraints[static_cast<int>(ConstraintKind::Bend)], 1);
}

TEST_F(MeshScene, SelfCollisionIsOffUnlessTheClothAsksAndABooleanIfGiven) {
  write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto plain = load({{"name", "c"}, {"mesh", "quad.obj"}});
  const auto colliding = load({{"name", "c"}, {"mesh", "quad.obj"}, {"self_collision", true}});
  ASSERT_TRUE(plain.ok() && colliding.ok()) << plain.error << colliding.error;
  EXPECT_FALSE(plain.scene->cloths[0].mesh->def.selfCollision);
  EXPECT_TRUE(colliding.scene->cloths[0].mesh->def.selfCollision);
  const drape_scene::SceneWorld built = drape_scene::buildWorld(*colliding.scene);
  EXPECT_TRUE(built.world.selfCollision(built.cloths[0]));
  const auto refused = load({{"name", "c"}, {"mesh", "quad.obj"}, {"self_collision", "on"}});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error.find(R"(cloths[0].self_collision: expected true or false, got "on")"), std::string::npos)
      << refused.error;
}

TEST_F(MeshScene, ShippedMeshScenesLoadAndPinWhatTheySay) {
  // The shipped tablecloth's weights pin it over a round table top of radius 0.45 m; its scene drops
  // it onto a table (colliders) instead.
  const auto pinned =
      load({{"name", "c"}, {"mesh", kSceneDirectory + "/meshes/tablecloth.gltf"}, {"pinned", "weights"}});
  ASSERT_TRUE(pinned.ok()) << pinned.error;
  const MeshClothDef& def = pinned.scene->cloths[0].mesh->def;
  for (std::uint32_t v : def.pinned) EXPECT_LE(std::hypot(def.positions[v].x, def.positions[v].z), 0.45f + 1e-5f);
  EXPECT_GT(def.pinned.size(), 100u);
  const auto table = drape_scene::loadSceneFile(kSceneDirectory + "/tablecloth.json");
  ASSERT_TRUE(table.ok()) << table.error;
  EXPECT_TRUE(table.scene->cloths[0].mesh->def.pinned.empty());
  EXPECT_FALSE(table.scene->colliders.empty());
  for (const char* name : {"flag", "cape"}) {
    const auto scene = drape_scene::loadSceneFile(kSceneDirectory + "/" + name + ".json");
    ASSERT_TRUE(scene.ok()) << scene.error;
    EXPECT_FALSE(scene.scene->cloths[0].mesh->def.pinned.empty()) << name;
    EXPECT_FALSE(scene.scene->cloths[0].mesh->cornerUvs.empty()) << name;
  }
}

TEST_F(MeshScene, AMeshWithUvsTakesACheckerFromTheSceneOrWhenOpenedAlone) {
  write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
  write("bare.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  auto squaresOf = [](const drape_scene::SceneResult& result) {
    EXPECT_TRUE(result.ok()) << result.error;
    return result.ok() ? result.scene->cloths[0].checkerSquares : -1;
  };
  EXPECT_EQ(squaresOf(load({{"name", "c"}, {"mesh", "quad.obj"}})), 0) << "plain unless the scene says";
  EXPECT_EQ(squaresOf(load({{"name", "c"}, {"mesh", "quad.obj"}, {"pattern", "checker"}})), 8);
  EXPECT_EQ(squaresOf(load({{"name", "c"}, {"mesh", "quad.obj"}, {"pattern", "checker"}, {"checker_squares", 2}})), 2);
  EXPECT_EQ(squaresOf(drape_scene::loadSceneFile(path("quad.obj"))), 8) << "drape demo quad.obj shows its UVs";
  EXPECT_EQ(squaresOf(drape_scene::loadSceneFile(path("bare.obj"))), 0) << "no UVs: plain";
  for (const char* name : {"flag", "cape", "tablecloth"})
    EXPECT_EQ(squaresOf(drape_scene::loadSceneFile(kSceneDirectory + "/" + name + ".json")), 8) << name;
}

TEST_F(MeshScene, MistakesAreNamedByTheirField) {
  write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const std::string scene = path("scene.json");
  auto errorOf = [&](const json& cloth) {
    const auto result = load(cloth);
    EXPECT_FALSE(result.ok());
    return result.error;
  };
  const json base = {{"name", "c"}, {"mesh", "quad.obj"}};
  auto with = [&](const char* key, const json& value) {
    json cloth = base;
    cloth[key] = value;
    return cloth;
  };
  EXPECT_EQ(errorOf(with("mesh", "gone.obj")).rfind(scene + ": cloths[0].mesh: " + path("gone.obj") + ": ", 0), 0u);
  EXPECT_NE(errorOf(with("origin", {0, 0, 0})).find("cloths[0].origin: unknown field"), std::string::npos);
  EXPECT_NE(errorOf(with("pinned", {7})).find("cloths[0].pinned[0]: expected a vertex index from 0 to 3"),
            std::string::npos);
  EXPECT_NE(errorOf(with("pinned", "weights")).find("cloths[0].pinned: expected pin weights"), std::string::npos);
  EXPECT_NE(errorOf(with("pinned", {{"box", {{"min", {5, 5, 5}}, {"max", {6, 6, 6}}}}})).find("holds none"),
            std::string::npos);
  EXPECT_NE(errorOf(with("transform", {{"scale", 0}})).find("cloths[0].transform.scale"), std::string::npos);
  EXPECT_NE(errorOf(with("transform", {{"scale", 1e30}})).find("kMaxClothSize"), std::string::npos);
  EXPECT_NE(errorOf(with("weld_distance", -1)).find("cloths[0].weld_distance"), std::string::npos);
  EXPECT_NE(errorOf(with("bend_model", "hinges")).find(R"(cloths[0].bend_model: expected "links" or "dihedral")"),
            std::string::npos);
  EXPECT_NE(errorOf(with("pattern", "checker"))
                .find(R"(cloths[0].pattern: expected "plain": a checker is drawn over UVs, and )" + path("quad.obj") +
                      " has none"),
            std::string::npos);
  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_NE(errorOf(with("mesh", "flat.obj")).find("none is left"), std::string::npos);
}

}  // namespace
}  // namespace drape
