// `drape export`: the OBJ sequence and the PC2 cache read back give the positions of the dump of the
// same run (the same bytes: floats are written exactly), in the order of the cloth's definition,
// for a grid scene and for a mesh scene; frame rates and ranges pick the frames they say; bad
// options exit with 2 and write nothing.

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "drape_mesh/animation_export.h"
#include "drape_mesh/mesh_file.h"
#include "program_run.h"
#include "temporary_directory.h"

namespace {

using drape::test::ProgramRun;
using drape::test::quoted;
using drape::test::readFile;

const std::string kSceneDirectory = std::string(DRAPE_SOURCE_DIR) + "/scenes";

class Export : public drape::test::TemporaryDirectoryTest {
 protected:
  ProgramRun drape(const std::string& arguments) const {
    return drape::test::runShell(std::string(DRAPE_CLI_PATH) + " " + arguments, path("stderr.txt"));
  }
  // Every cloth's positions in a dump, one after another.
  std::vector<float> dumpPositions(const std::string& scene, int steps) {
    const ProgramRun run =
        drape("run " + quoted(scene) + " --steps " + std::to_string(steps) + " --dump " + quoted(path("dump.json")));
    EXPECT_EQ(run.status, 0) << run.error;
    std::vector<float> positions;
    const nlohmann::json dump = nlohmann::json::parse(readFile(path("dump.json")));
    for (const auto& cloth : dump["cloths"])
      for (const auto& p : cloth["positions"])
        for (int k = 0; k < 3; ++k) positions.push_back(p[k].get<float>());
    return positions;
  }
  // The `v` lines of an OBJ file, read by the mesh loader (tinyobjloader).
  static std::vector<float> objPositions(const std::string& file) {
    const drape_mesh::MeshLoad load = drape_mesh::loadMeshFile(file);
    EXPECT_TRUE(load.ok()) << load.error;
    std::vector<float> positions;
    if (!load.ok()) return positions;
    for (const drape::Vec3& p : load.mesh->positions) positions.insert(positions.end(), {p.x, p.y, p.z});
    return positions;
  }
};

// Within 1e-6 relative (the bound; they are in fact the same floats).
void expectSamePositions(const std::vector<float>& a, const std::vector<float>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k)
    ASSERT_NEAR(a[k], b[k], 1e-6f * std::max(1.0f, std::fabs(b[k]))) << what << ", coordinate " << k;
}

TEST_F(Export, AnObjSequenceAndAPointCacheReadBackAsTheDumpOfTheSameRun) {
  for (const char* scene : {"hanging.json", "tablecloth.json", "flag.json", "rail.json"}) {
    const std::string file = kSceneDirectory + "/" + scene;
    constexpr int kSteps = 45;
    const std::vector<float> dumped = dumpPositions(file, kSteps);
    ProgramRun run = drape("export " + quoted(file) + " --steps 45 --fps 20 --out " + quoted(path("anim.obj")));
    ASSERT_EQ(run.status, 0) << run.error;
    // 45 steps of 1/60 s at 20 fps: frames 0 .. 15, frame 15 at step 45.
    EXPECT_TRUE(std::filesystem::exists(path("anim_0000.obj")));
    EXPECT_FALSE(std::filesystem::exists(path("anim_0016.obj")));
    expectSamePositions(objPositions(path("anim_0015.obj")), dumped, std::string(scene) + " OBJ");
    run = drape("export " + quoted(file) + " --steps 45 --out " + quoted(path("anim.pc2")));
    ASSERT_EQ(run.status, 0) << run.error;
    const drape_mesh::PointCache cache = drape_mesh::readPc2(readFile(path("anim.pc2")));
    ASSERT_TRUE(cache.error.empty()) << cache.error;
    ASSERT_EQ(cache.samples.size(), 46u);  // one a step, and the start
    EXPECT_EQ(cache.startFrame, 0.0f);
    expectSamePositions(cache.samples.back(), dumped, std::string(scene) + " PC2");
    // The rest mesh is the first sample, and has the cache's vertex count.
    expectSamePositions(objPositions(path("anim.obj")), cache.samples.front(), std::string(scene) + " rest mesh");
  }
}

TEST_F(Export, AGltfFileHoldsEveryFrameAsAMorphTargetOfTheFirst) {
  // Frame k of a cloth is its base positions plus target k - 1; the last is the dump of the same run.
  for (const char* scene : {"hanging.json", "tablecloth.json"}) {
    const std::string file = kSceneDirectory + "/" + scene;
    const std::vector<float> dumped = dumpPositions(file, 30);
    const ProgramRun run = drape("export " + quoted(file) + " --steps 30 --fps 60 --out " + quoted(path("anim.glb")));
    ASSERT_EQ(run.status, 0) << run.error;
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path("anim.glb"))) << error;
    auto floats = [&](int accessorIndex) {
      const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessorIndex)];
      const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
      const unsigned char* data = model.buffers[0].data.data() + view.byteOffset + accessor.byteOffset;
      std::vector<float> values(accessor.count * 3);
      std::memcpy(values.data(), data, values.size() * sizeof(float));
      return values;
    };
    std::vector<float> last;
    for (const tinygltf::Mesh& mesh : model.meshes) {
      if (mesh.primitives[0].targets.empty()) continue;   // the sphere and the ground
      ASSERT_EQ(mesh.primitives[0].targets.size(), 30u);  // frames 1 .. 30
      const std::vector<float> base = floats(mesh.primitives[0].attributes.at("POSITION"));
      const std::vector<float> delta = floats(mesh.primitives[0].targets.back().at("POSITION"));
      for (std::size_t k = 0; k < base.size(); ++k) last.push_back(base[k] + delta[k]);
    }
    expectSamePositions(last, dumped, std::string(scene) + " glTF");
    ASSERT_EQ(model.animations.size(), 1u);
  }
}

TEST_F(Export, AMeshIsExportedInItsFilesVertexOrderWithItsUvs) {
  const std::string scene = kSceneDirectory + "/cape.json";
  const ProgramRun run = drape("export " + quoted(scene) + " --steps 2 --out " + quoted(path("cape.obj")));
  ASSERT_EQ(run.status, 0) << run.error;
  const drape_mesh::MeshLoad source = drape_mesh::loadMeshFile(kSceneDirectory + "/meshes/cape.obj");
  const drape_mesh::MeshLoad first = drape_mesh::loadMeshFile(path("cape_0000.obj"));
  ASSERT_TRUE(source.ok() && first.ok());
  EXPECT_EQ(first.mesh->triangles, source.mesh->triangles);
  EXPECT_EQ(first.mesh->cornerUvs, source.mesh->cornerUvs);
  // Frame 0 is the mesh as the scene placed it: the file's vertices moved up by 1.75 m.
  ASSERT_EQ(first.mesh->positions.size(), source.mesh->positions.size());
  for (std::size_t v = 0; v < source.mesh->positions.size(); ++v)
    ASSERT_NEAR(first.mesh->positions[v].y, source.mesh->positions[v].y + 1.75f, 1e-6f) << v;
}

// A cloth that tears keeps one topology in every format: three vertices per triangle as built, each
// at its corner's particle or copy now, a dropped triangle shrunk to a point.
TEST_F(Export, ATearingCurtainKeepsItsTrianglesAsBuiltInEveryFrame) {
  const std::string scene = kSceneDirectory + "/tearing.json";
  ProgramRun run = drape("export " + quoted(scene) + " --seconds 1.5 --fps 4 --out " + quoted(path("torn.obj")));
  ASSERT_EQ(run.status, 0) << run.error;
  const drape_mesh::MeshLoad first = drape_mesh::loadMeshFile(path("torn_0000.obj"));
  const drape_mesh::MeshLoad last = drape_mesh::loadMeshFile(path("torn_0006.obj"));
  ASSERT_TRUE(first.ok() && last.ok());
  constexpr std::size_t kTriangles = 59 * 49 * 2;  // a 60 x 50 grid
  EXPECT_EQ(first.mesh->triangles.size(), 3 * kTriangles);
  EXPECT_EQ(last.mesh->triangles, first.mesh->triangles);
  EXPECT_EQ(last.mesh->positions.size(), 3 * kTriangles);
  EXPECT_EQ(last.mesh->cornerUvs.size(), 6 * kTriangles);
  // By 1.5 s balls have torn it: some triangles are gone (a point), none at the start.
  auto points = [](const drape_mesh::MeshLoad& load) {
    int count = 0;
    const std::vector<drape::Vec3>& p = load.mesh->positions;
    for (std::size_t c = 0; c < p.size(); c += 3) count += p[c] == p[c + 1] && p[c] == p[c + 2] ? 1 : 0;
    return count;
  };
  EXPECT_EQ(points(first), 0);
  EXPECT_GT(points(last), 0);
  run = drape("export " + quoted(scene) + " --seconds 1.5 --fps 4 --out " + quoted(path("torn.glb")));
  ASSERT_EQ(run.status, 0) << run.error;
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path("torn.glb"))) << error;
}

TEST_F(Export, FrameRangesPickTheirFrames) {
  const std::string scene = kSceneDirectory + "/net.json";
  const ProgramRun run =
      drape("export " + quoted(scene) + " --seconds 2 --fps 10 --from 0.5 --to 1 --out " + quoted(path("net.pc2")));
  ASSERT_EQ(run.status, 0) << run.error;
  const drape_mesh::PointCache cache = drape_mesh::readPc2(readFile(path("net.pc2")));
  EXPECT_EQ(cache.samples.size(), 6u);  // frames 5 .. 10
  EXPECT_EQ(cache.startFrame, 5.0f);
}

TEST_F(Export, BadOptionsExitWithTwoAndWriteNothing) {
  const std::string scene = kSceneDirectory + "/hanging.json";
  for (const std::string& arguments :
       {"export " + quoted(scene) + " --out " + quoted(path("x.stl")),
        "export " + quoted(scene) + " --out " + quoted(path("missing/x.obj")),
        "export " + quoted(scene) + " --fps 0 --out " + quoted(path("x.obj")),
        "export " + quoted(scene) + " --seconds 1e12 --out " + quoted(path("x.obj")),
        "export " + quoted(scene) + " --from 2 --to 1 --out " + quoted(path("x.obj")),
        "export " + quoted(scene) + " --steps 10 --from 5 --out " + quoted(path("x.obj")),
        "export " + quoted(path("none.json")) + " --out " + quoted(path("x.obj"))}) {
    const ProgramRun run = drape(arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_EQ(run.error.rfind("drape: ", 0), 0u) << arguments << ": " << run.error;
  }
  EXPECT_EQ(filesInDirectory(), std::vector<std::string>{});
}

}  // namespace
