// Drawing a frame allocates nothing once the world's buffers exist: Renderer::draw streams vertices
// and instances into buffers made on the first frame. Counts operator new in this program (our code
// and the C++ parts of Mesa's shader compiler; Mesa's C allocations are not counted).

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "drape/collider_def.h"
#include "drape_render/offscreen.h"
#include "drape_render/renderer.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

TEST(RenderAllocation, DrawingFramesOfABusySceneAllocatesNothing) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/hanging.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  drape_render::OffscreenTarget target(160, 90);
  ASSERT_EQ(target.error(), "");
  drape_render::Renderer renderer;
  ASSERT_EQ(renderer.error(), "");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(*loaded.scene);
  drape::World& world = sceneWorld.world;
  const drape_render::Camera camera{loaded.scene->camera->position, loaded.scene->camera->target,
                                    loaded.scene->camera->fov};
  drape_render::RenderOptions grabbing;
  grabbing.highlightCloth = sceneWorld.cloths[0];
  grabbing.highlightParticle = 10;
  // Warm-up: the first frames make the buffers and let the driver compile its shader variants, with
  // and without spheres and the highlight.
  for (int frame = 0; frame < 50; ++frame) {
    world.step();
    renderer.draw(world, camera, 160, 90, frame % 2 == 0 ? grabbing : drape_render::RenderOptions{});
  }
  ASSERT_GT(world.liveSphereCount(), 0);
  long during = 0;
  for (int frame = 0; frame < 120; ++frame) {
    world.step();
    if (frame % 20 == 0) world.fire(sceneWorld.cannons[0]);
    const long before = drape::test::allocationCount.load();
    renderer.draw(world, camera, 160, 90, frame % 2 == 0 ? grabbing : drape_render::RenderOptions{});
    during += drape::test::allocationCount.load() - before;
  }
  EXPECT_EQ(during, 0);
}

// A checkered mesh cloth: its drawn vertices (split at UV seams) are gathered from its particles'
// every frame into arrays made with the buffers.
TEST(RenderAllocation, DrawingACheckeredMeshClothAllocatesNothing) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/flag.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const drape_scene::NamedCloth& cloth = loaded.scene->cloths[0];
  ASSERT_TRUE(cloth.mesh && cloth.checkerSquares > 0);
  drape_render::OffscreenTarget target(160, 90);
  ASSERT_EQ(target.error(), "");
  drape_render::Renderer renderer;
  ASSERT_EQ(renderer.error(), "");
  renderer.setClothSurfaces({{cloth.checkerSquares, cloth.mesh->def.triangles, cloth.mesh->cornerUvs}});
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(*loaded.scene);
  drape::World& world = sceneWorld.world;
  const drape_render::Camera camera{loaded.scene->camera->position, loaded.scene->camera->target,
                                    loaded.scene->camera->fov};
  for (int frame = 0; frame < 20; ++frame) {
    world.step();
    renderer.draw(world, camera, 160, 90);
  }
  long during = 0;
  for (int frame = 0; frame < 60; ++frame) {
    world.step();
    const long before = drape::test::allocationCount.load();
    renderer.draw(world, camera, 160, 90);
    during += drape::test::allocationCount.load() - before;
  }
  EXPECT_EQ(during, 0);
}

// Colliders, one of them moving (the rail scene's pole): their meshes are made when their shapes are
// given, and a frame only places them.
TEST(RenderAllocation, DrawingMovingCollidersAllocatesNothing) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/rail.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  ASSERT_FALSE(loaded.scene->colliders.empty());
  drape_render::OffscreenTarget target(160, 90);
  ASSERT_EQ(target.error(), "");
  drape_render::Renderer renderer;
  ASSERT_EQ(renderer.error(), "");
  std::vector<drape::ColliderShape> shapes;
  for (const drape_scene::NamedCollider& collider : loaded.scene->colliders) shapes.push_back(collider.collider.shape);
  renderer.setColliderShapes(shapes);
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(*loaded.scene);
  const drape_render::Camera camera{loaded.scene->camera->position, loaded.scene->camera->target,
                                    loaded.scene->camera->fov};
  for (int frame = 0; frame < 20; ++frame) {
    drape_scene::stepScene(sceneWorld);
    renderer.draw(sceneWorld.world, camera, 160, 90);
  }
  long during = 0;
  for (int frame = 0; frame < 60; ++frame) {
    drape_scene::stepScene(sceneWorld);
    const long before = drape::test::allocationCount.load();
    const drape_render::FrameStats stats = renderer.draw(sceneWorld.world, camera, 160, 90);
    during += drape::test::allocationCount.load() - before;
    ASSERT_EQ(stats.colliders, static_cast<int>(shapes.size()));
  }
  EXPECT_EQ(during, 0);
}

}  // namespace
