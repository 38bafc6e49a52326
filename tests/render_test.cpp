// Tests of drape_render: camera math, picking, and images of the seed scenes rendered offscreen
// (EGL surfaceless, Mesa llvmpipe), checked for what the camera should see and against a reference.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cloth_surfaces.h"
#include "drape/drape.h"
#include "drape_render/camera.h"
#include "drape_render/image.h"
#include "drape_render/offscreen.h"
#include "drape_render/picking.h"
#include "drape_render/renderer.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "test_support.h"

// Mesa's GL driver keeps allocations until exit; under AddressSanitizer they would be reported as leaks.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

using drape::Vec3;
using drape_render::Camera;
using drape_render::Image;

constexpr int kWidth = 320;
constexpr int kHeight = 180;

// --- projection helpers ---

struct Pixel {
  float x = 0.0f, y = 0.0f;  // image coordinates, y down
  bool inFront = false;
};

Pixel project(const Camera& camera, Vec3 p, int width = kWidth, int height = kHeight) {
  const drape_render::Mat4 m =
      drape_render::multiply(drape_render::projectionMatrix(camera, float(width) / float(height), 0.05f, 500.0f),
                             drape_render::viewMatrix(camera));
  float clip[4];
  for (int row = 0; row < 4; ++row)
    clip[row] = m.m[0 * 4 + row] * p.x + m.m[1 * 4 + row] * p.y + m.m[2 * 4 + row] * p.z + m.m[3 * 4 + row];
  return {(clip[0] / clip[3] + 1.0f) * 0.5f * float(width), (1.0f - clip[1] / clip[3]) * 0.5f * float(height),
          clip[3] > 0.0f};
}

struct Rect {
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  void include(Pixel p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  bool contains(int x, int y) const {
    const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
    return cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1;
  }
  float area() const { return std::max(0.0f, x1 - x0) * std::max(0.0f, y1 - y0); }
};

Rect clothRect(const drape::World& world, int cloth, const Camera& camera) {
  const drape::ClothView view = world.cloth(world.clothId(cloth));
  Rect rect;
  for (std::size_t k = 0; k < view.x.size(); ++k) rect.include(project(camera, drape::test::particle(view, k)));
  return rect;
}

// --- pixel classes (the renderer's palette: crimson and teal cloth, amber cannon balls) ---

// Crimson: red well above equal green and blue (the brown carriage has green well above blue).
bool isCrimson(const std::uint8_t* p) {
  return p[0] > 60 && p[0] > 1.5 * p[1] && p[0] > 1.5 * p[2] && std::abs(int(p[1]) - int(p[2])) <= 0.3 * p[1] + 6;
}
bool isTeal(const std::uint8_t* p) {
  return p[1] > 60 && p[2] > 60 && p[0] < 0.8 * p[1] && std::abs(int(p[1]) - int(p[2])) < 0.25 * std::max(p[1], p[2]);
}
bool isAmber(const std::uint8_t* p) { return p[0] > 150 && p[1] > 80 && p[0] > p[1] && p[2] < 0.45 * p[1]; }

template <class Predicate>
int countPixels(const Image& image, Predicate predicate, const Rect* inside = nullptr) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (predicate(image.at(x, y)) && (inside == nullptr || inside->contains(x, y))) ++count;
  return count;
}

// --- rendering ---

drape_scene::Scene loadScene(const std::string& name) {
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name);
  EXPECT_TRUE(loaded.ok()) << loaded.error;
  return *loaded.scene;
}

Camera sceneCamera(const drape_scene::Scene& scene) {
  return {scene.camera->position, scene.camera->target, scene.camera->fov};
}

/// One offscreen target and renderer for the whole test program (a context per test would also work,
/// but costs time).
class Offscreen : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    target_ = new drape_render::OffscreenTarget(kWidth, kHeight);
    ASSERT_EQ(target_->error(), "");
    renderer_ = new drape_render::Renderer();
    ASSERT_EQ(renderer_->error(), "");
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete target_;
  }

  static Image render(const drape::World& world, const Camera& camera,
                      const drape_render::RenderOptions& options = {}) {
    target_->bind();
    renderer_->draw(world, camera, kWidth, kHeight, options);
    Image image;
    target_->read(image);
    return image;
  }

  /// The world drawn with these cloth surfaces; the renderer is left with none, for the other tests.
  static Image render(const drape::World& world, const Camera& camera,
                      std::vector<drape_render::ClothSurface> surfaces) {
    renderer_->setClothSurfaces(std::move(surfaces));
    Image image = render(world, camera);
    renderer_->setClothSurfaces({});
    return image;
  }

  static void steps(drape::World& world, int count) {
    for (int i = 0; i < count; ++i) world.step();
  }

  static drape_render::OffscreenTarget* target_;
  static drape_render::Renderer* renderer_;
};

drape_render::OffscreenTarget* Offscreen::target_ = nullptr;
drape_render::Renderer* Offscreen::renderer_ = nullptr;

/// Saves an image next to the test binary when an assertion about it fails, to look at.
void keepForInspection(const Image& image, const std::string& name) {
  std::ofstream(name + ".png", std::ios::binary) << drape_render::encodePng(image);
}

}  // namespace

// --- camera and picking (no GL) ---

TEST(Camera, TargetProjectsToTheImageCentreAndTheRayThroughTheCentreHitsIt) {
  const Camera camera{{1.0f, 3.0f, 7.0f}, {-0.5f, 1.0f, 0.0f}, 50.0f};
  const Pixel centre = project(camera, camera.target);
  EXPECT_NEAR(centre.x, kWidth / 2.0f, 1e-3f);
  EXPECT_NEAR(centre.y, kHeight / 2.0f, 1e-3f);
  const drape_render::Ray ray = drape_render::cameraRay(camera, float(kWidth) / kHeight, 0.0f, 0.0f);
  const Vec3 expected = drape::normalize(camera.target - camera.position);
  EXPECT_NEAR(drape::dot(ray.direction, expected), 1.0f, 1e-6f);
}

TEST(Camera, RayThroughAPixelPassesThroughThePointThatProjectsThere) {
  const Camera camera{{0.0f, 2.5f, 9.0f}, {0.0f, 1.6f, 0.0f}, 45.0f};
  const Vec3 point{1.3f, 0.4f, -2.0f};
  const Pixel pixel = project(camera, point);
  const float ndcX = pixel.x / kWidth * 2.0f - 1.0f, ndcY = 1.0f - pixel.y / kHeight * 2.0f;
  const drape_render::Ray ray = drape_render::cameraRay(camera, float(kWidth) / kHeight, ndcX, ndcY);
  const Vec3 toPoint = point - ray.origin;
  const float offRay = drape::length(toPoint - ray.direction * drape::dot(toPoint, ray.direction));
  EXPECT_LT(offRay, 1e-4f);
}

TEST(Camera, OrbitRoundTripsACameraAndClampsPitchAndDistance) {
  const Camera camera{{2.0f, 4.0f, 6.0f}, {0.0f, 1.0f, 0.0f}, 40.0f};
  drape_render::OrbitCamera orbit = drape_render::OrbitCamera::fromCamera(camera);
  const Camera back = orbit.camera();
  EXPECT_LT(drape::length(back.position - camera.position), 1e-4f);
  EXPECT_EQ(back.fovDegrees, 40.0f);
  orbit.rotate(0.0f, 10.0f);
  EXPECT_LT(orbit.pitch, 1.56f);  // +-89 degrees
  orbit.zoom(1e-6f);
  EXPECT_GE(orbit.distance, 0.2f);
  orbit.zoom(1e9f);
  EXPECT_LE(orbit.distance, 500.0f);
  const Vec3 target = orbit.target;
  orbit.pan(0.1f, 0.0f);  // moves sideways, perpendicular to the view
  const Vec3 moved = orbit.target - target;
  EXPECT_NEAR(drape::length(moved), 0.1f * orbit.distance, 1e-4f);
  EXPECT_NEAR(drape::dot(moved, drape::normalize(orbit.camera().position - orbit.target)), 0.0f, 1e-4f);
}

TEST(Camera, FrameWorldKeepsEveryClothParticleInTheImage) {
  drape::World world(drape::test::makeWorldDef());
  world.addCloth(drape::test::makeCurtain(10, 3.0f, 4.0f, drape::PinPattern::FirstRow));
  drape::CannonDef cannon;
  cannon.position = {4.0f, 1.0f, 6.0f};
  world.addCannon(cannon);
  const Camera camera = drape_render::frameWorld(world);
  const Rect rect = clothRect(world, 0, camera);
  EXPECT_GE(rect.x0, 0.0f);
  EXPECT_LE(rect.x1, kWidth);
  EXPECT_GE(rect.y0, 0.0f);
  EXPECT_LE(rect.y1, kHeight);
  const Pixel muzzle = project(camera, cannon.position);
  EXPECT_TRUE(muzzle.inFront && muzzle.x >= 0 && muzzle.x <= kWidth && muzzle.y >= 0 && muzzle.y <= kHeight);
}

TEST(Picking, RayThroughAParticlePicksItAndARayBesideTheClothPicksNothing) {
  drape::World world(drape::test::makeWorldDef());
  const drape::ClothId cloth = world.addCloth(drape::test::makeCurtain(11, 2.0f, 3.0f, drape::PinPattern::FirstRow));
  const drape::ClothView view = world.cloth(cloth);
  const std::size_t wanted = 5 * 11 + 7;
  const Vec3 eye{0.3f, 2.0f, 5.0f};
  const drape_render::Ray ray{eye, drape::normalize(drape::test::particle(view, wanted) - eye)};
  const auto pick = drape_render::pickParticle(world, ray, 0.05f);
  ASSERT_TRUE(pick.has_value());
  EXPECT_EQ(pick->cloth, cloth);
  EXPECT_EQ(pick->particle, int(wanted));
  EXPECT_NEAR(pick->depth, drape::length(drape::test::particle(view, wanted) - eye), 1e-4f);
  EXPECT_FALSE(drape_render::pickParticle(world, {eye, drape::normalize(Vec3{3.0f, 0.0f, -1.0f})}, 0.05f));
  EXPECT_FALSE(drape_render::pickParticle(world, {eye, drape::normalize(Vec3{0.0f, 0.0f, 1.0f})}, 0.05f))
      << "the cloth is behind this ray";
}

// --- images (EGL, llvmpipe) ---

TEST_F(Offscreen, ReportsTheRendererName) {
  EXPECT_FALSE(drape_render::Renderer::rendererName().empty());
  EXPECT_NE(drape_render::Renderer::rendererName(), "unknown");
}

TEST_F(Offscreen, HangingSceneShowsBothCurtainsWhereTheCameraSeesThem) {
  const drape_scene::Scene scene = loadScene("hanging.json");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  steps(sceneWorld.world, 1);
  const Camera camera = sceneCamera(scene);
  const Image image = render(sceneWorld.world, camera);
  const Rect left = clothRect(sceneWorld.world, 0, camera), right = clothRect(sceneWorld.world, 1, camera);
  const int crimson = countPixels(image, isCrimson), teal = countPixels(image, isTeal);
  // A flat curtain fills its projected rectangle; allow for shading and edges.
  EXPECT_GT(countPixels(image, isCrimson, &left), 0.8 * left.area());
  EXPECT_GT(countPixels(image, isTeal, &right), 0.8 * right.area());
  // And its colour is nowhere else (a little slack for antialiased edges).
  EXPECT_GT(countPixels(image, isCrimson, &left), 0.97 * crimson);
  EXPECT_GT(countPixels(image, isTeal, &right), 0.97 * teal);
  EXPECT_EQ(countPixels(image, isAmber), 0) << "no ball fired yet";
  if (HasFailure()) keepForInspection(image, "hanging_curtains");
}

TEST_F(Offscreen, SpheresAppearAfterTheCannonsFire) {
  const drape_scene::Scene scene = loadScene("hanging.json");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  const Camera camera = sceneCamera(scene);
  steps(sceneWorld.world, 20);  // 0.33 s: nothing fired (first shot at 0.5 s)
  EXPECT_EQ(countPixels(render(sceneWorld.world, camera), isAmber), 0);
  steps(sceneWorld.world, 20);  // 0.67 s: the left cannon's first ball is in flight
  ASSERT_EQ(sceneWorld.world.liveSphereCount(), 1);
  drape::SphereId ball[1];
  sceneWorld.world.liveSpheres(ball);
  const drape::SphereState state = sceneWorld.world.sphere(ball[0]);
  const Image image = render(sceneWorld.world, camera);
  // The ball's disc on screen: radius r at distance d covers about (r / d) / tan(fov / 2) * h / 2 pixels.
  const float distance = drape::length(state.position - camera.position);
  const float pixels =
      state.radius / distance / std::tan(0.5f * camera.fovDegrees * 3.14159265f / 180.0f) * kHeight / 2;
  const Pixel centre = project(camera, state.position);
  Rect around;
  around.include({centre.x - pixels - 1, centre.y - pixels - 1, true});
  around.include({centre.x + pixels + 1, centre.y + pixels + 1, true});
  const int amber = countPixels(image, isAmber);
  EXPECT_GT(amber, 0.5 * 3.14159 * pixels * pixels);
  EXPECT_EQ(countPixels(image, isAmber, &around), amber) << "amber only where the ball is";
  if (HasFailure()) keepForInspection(image, "hanging_ball");
}

TEST_F(Offscreen, NetSceneShowsTheNetWhereTheCameraSeesItAndTheBallsItCatches) {
  const drape_scene::Scene scene = loadScene("net.json");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  const Camera camera = sceneCamera(scene);
  steps(sceneWorld.world, 20);  // 0.33 s: the first ball is fired at 0.5 s
  Image image = render(sceneWorld.world, camera);
  const Rect net = clothRect(sceneWorld.world, 0, camera);
  const int crimson = countPixels(image, isCrimson);
  // Seen from above at a slant the square net projects to a trapezoid: more than half its bounding
  // rectangle, and nearly all of the crimson is inside that rectangle.
  EXPECT_GT(countPixels(image, isCrimson, &net), 0.5 * net.area());
  EXPECT_GT(countPixels(image, isCrimson, &net), 0.97 * crimson);
  EXPECT_EQ(countPixels(image, isAmber), 0) << "no ball fired yet";
  steps(sceneWorld.world, 280);  // 5 s: all four balls fired and caught
  image = render(sceneWorld.world, camera);
  EXPECT_EQ(sceneWorld.world.liveSphereCount(), 4);
  const Rect held = clothRect(sceneWorld.world, 0, camera);
  const int amber = countPixels(image, isAmber);
  EXPECT_GT(amber, 4 * 20) << "four balls of several pixels each";
  EXPECT_GT(countPixels(image, isAmber, &held), 0.95 * amber) << "the balls are over the net";
  if (HasFailure()) keepForInspection(image, "net_balls");
}

TEST_F(Offscreen, ImageIsNeitherBlankNorUniform) {
  const drape_scene::Scene scene = loadScene("net.json");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  const Image image = render(sceneWorld.world, sceneCamera(scene));
  double sum = 0.0, sumSquares = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      const double luminance = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      sum += luminance;
      sumSquares += luminance * luminance;
    }
  }
  const double n = double(image.width) * image.height;
  const double mean = sum / n, deviation = std::sqrt(std::max(0.0, sumSquares / n - mean * mean));
  EXPECT_GT(mean, 40.0) << "not black";
  EXPECT_LT(mean, 235.0) << "not white";
  EXPECT_GT(deviation, 12.0) << "sky, ground and cloth differ";
}

TEST_F(Offscreen, SkyIsBlueAboveAndTheGroundIsCheckered) {
  const drape_scene::Scene scene = loadScene("hanging.json");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  const Image image = render(sceneWorld.world, sceneCamera(scene));
  const std::uint8_t* top = image.at(kWidth / 2, 0);
  EXPECT_GT(int(top[2]) - int(top[0]), 40) << "the sky is blue at the top";
  // Along a row near the bottom (ground close to the camera) the brightness alternates.
  int changes = 0;
  bool brighter = false;
  for (int x = 1; x < kWidth; ++x) {
    const int step = int(image.at(x, kHeight - 30)[1]) - int(image.at(x - 1, kHeight - 30)[1]);
    if (std::abs(step) > 12 && (step > 0) != brighter) ++changes, brighter = step > 0;
  }
  EXPECT_GE(changes, 6) << "light and dark squares";
  if (HasFailure()) keepForInspection(image, "hanging_sky_ground");
}

TEST_F(Offscreen, FrontAndBackOfTheClothAreDistinguishable) {
  drape::WorldDef def = drape::test::makeWorldDef();
  def.gravity = {};
  drape::World world(def);
  world.addCloth(drape::test::makeCurtain(10, 2.0f, 2.0f, drape::PinPattern::FirstRow));  // faces -z
  const Camera fromFront{{0.0f, 1.0f, -5.0f}, {0.0f, 1.0f, 0.0f}, 45.0f};
  const Camera fromBack{{0.0f, 1.0f, 5.0f}, {0.0f, 1.0f, 0.0f}, 45.0f};
  const Image front = render(world, fromFront), back = render(world, fromBack);
  const std::uint8_t* f = front.at(kWidth / 2, kHeight / 2);
  const std::uint8_t* b = back.at(kWidth / 2, kHeight / 2);
  EXPECT_TRUE(isCrimson(f) && isCrimson(b))
      << "both sides are the cloth's colour: front " << int(f[0]) << "," << int(f[1]) << "," << int(f[2]) << " back "
      << int(b[0]) << "," << int(b[1]) << "," << int(b[2]);
  EXPECT_GT(std::abs(int(f[1]) - int(b[1])) + std::abs(int(f[2]) - int(b[2])), 60) << "but not the same shade";
}

TEST_F(Offscreen, CannonTurnsWithItsAim) {
  drape::WorldDef def = drape::test::makeWorldDef();
  def.ground = drape::GroundDef{};
  drape::World world(def);
  drape::CannonDef cannon;
  cannon.position = {0.0f, 1.0f, 0.0f};
  const drape::CannonId id = world.addCannon(cannon);
  const Camera camera{{0.0f, 2.0f, 4.0f}, {0.0f, 0.7f, 0.0f}, 45.0f};
  const Image ahead = render(world, camera);
  world.aimCannon(id, drape::aimDirection(1.2f, 0.0f));
  const Image turned = render(world, camera);
  world.aimCannon(id, drape::aimDirection(1.2f, 0.8f));
  const Image raised = render(world, camera);
  auto differing = [](const Image& a, const Image& b) {
    int count = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 3)
      count +=
          std::abs(int(a.pixels[i]) - int(b.pixels[i])) + std::abs(int(a.pixels[i + 1]) - int(b.pixels[i + 1])) > 40;
    return count;
  };
  EXPECT_GT(differing(ahead, turned), 300);
  EXPECT_GT(differing(turned, raised), 300);
}

// --- colliders (their shapes from the caller) ---

namespace {

// The colliders' pale oak: red a little above green, green above blue (the ground's squares have
// green above red, the sky blue above both, the cloths far more red, green or blue than this).
bool isColliderColour(const std::uint8_t* p) {
  return p[0] > 60 && p[0] >= p[1] && p[1] >= p[2] && p[0] - p[2] >= 12 && p[0] < 1.15 * p[1];
}

/// A world with a ground and a box on it, 1 m on a side and turned by 30 degrees about y.
struct BoxOnTheGround {
  drape::World world{[] {
    drape::WorldDef def = drape::test::makeWorldDef();
    def.ground = drape::GroundDef{};
    return def;
  }()};
  drape::ColliderDef box;
  BoxOnTheGround() {
    box.shape = drape::BoxShape{{0.5f, 0.5f, 0.5f}};
    box.transform = {{0.0f, 0.5f, 0.0f}, drape::axisAngle({0.0f, 1.0f, 0.0f}, std::numbers::pi_v<float> / 6.0f)};
    world.addCollider(box);
  }
  /// The box's corners on the image, as a rectangle.
  Rect rect(const Camera& camera) const {
    Rect rect;
    for (int k = 0; k < 8; ++k)
      rect.include(
          project(camera, box.transform.apply({k & 1 ? 0.5f : -0.5f, k & 2 ? 0.5f : -0.5f, k & 4 ? 0.5f : -0.5f})));
    return rect;
  }
};

double luminance(const std::uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; }

}  // namespace

// The box is drawn where the world has it, in the colliders' colour, over most of the rectangle its
// corners span (a turned cube fills about two thirds of it) and nowhere else; without its shape it
// is not drawn at all. And it casts its shadow on the ground on the side away from the sun.
TEST_F(Offscreen, ABoxColliderIsDrawnWhereItIsAndCastsAShadow) {
  BoxOnTheGround scene;
  const drape::ColliderShape shapes[] = {scene.box.shape};
  const auto views = [&](const Camera& camera) {
    renderer_->setColliderShapes(shapes);
    Image drawn = render(scene.world, camera);
    renderer_->setColliderShapes({});
    return std::pair{drawn, render(scene.world, camera)};
  };
  // From the sun's side, where its faces are lit.
  const Camera sunny{{2.5f, 2.6f, 3.6f}, {0.0f, 0.4f, 0.0f}, 45.0f};
  const auto [drawn, bare] = views(sunny);
  const Rect rect = scene.rect(sunny);
  const int inside = countPixels(drawn, isColliderColour, &rect);
  EXPECT_GT(inside, 0.5 * rect.area()) << "of " << rect.area() << " pixels in the box's rectangle";
  EXPECT_LT(countPixels(drawn, isColliderColour) - inside, 0.02 * rect.area()) << "none outside it";
  EXPECT_EQ(countPixels(bare, isColliderColour, &rect), 0) << "not drawn without its shape";
  if (HasFailure()) keepForInspection(drawn, "box_collider");
  // From the other side: the sun is up along (0.35, 0.85, 0.5), so the shadow of the box's top falls
  // about 0.5 m beyond its foot towards -x and -z, in front of the box seen from there.
  const Camera shady{{-2.5f, 2.6f, -3.6f}, {0.0f, 0.4f, 0.0f}, 45.0f};
  const auto [shadowed, unshadowed] = views(shady);
  const Pixel shadow = project(shady, {-0.75f, 0.0f, -0.95f});
  const double shaded = luminance(shadowed.at(int(shadow.x), int(shadow.y)));
  const double lit = luminance(unshadowed.at(int(shadow.x), int(shadow.y)));
  EXPECT_LT(shaded, 0.8 * lit) << "the ground in the box's shadow";
  if (HasFailure()) keepForInspection(shadowed, "box_collider_shadow");
}

// Every shape is drawn: a sphere, a capsule lying down, a mesh and a plane each cover pixels of the
// colliders' colour where they are.
TEST_F(Offscreen, EveryColliderShapeIsDrawn) {
  drape::WorldDef def = drape::test::makeWorldDef();
  drape::World world(def);
  drape::TriangleMeshShape sheet;
  sheet.vertices = {{-0.4f, -0.4f, 0.0f}, {0.4f, -0.4f, 0.0f}, {0.4f, 0.4f, 0.0f}, {-0.4f, 0.4f, 0.0f}};
  sheet.triangles = {0, 1, 2, 0, 2, 3};
  const drape::ColliderShape shapes[] = {drape::SphereShape{0.4f}, drape::CapsuleShape{0.2f, 0.4f}, sheet,
                                         drape::PlaneShape{}};
  const Vec3 places[] = {{-1.5f, 1.0f, 0.0f}, {-0.3f, 1.0f, 0.0f}, {1.2f, 1.0f, 0.0f}, {0.0f, -0.2f, 0.0f}};
  for (std::size_t i = 0; i < std::size(shapes); ++i) {
    drape::ColliderDef collider;
    collider.shape = shapes[i];
    collider.transform.position = places[i];
    if (i == 1) collider.transform.rotation = drape::axisAngle({0.0f, 0.0f, 1.0f}, std::numbers::pi_v<float> / 2.0f);
    world.addCollider(collider);
  }
  const Camera camera{{0.0f, 1.6f, 4.0f}, {0.0f, 0.8f, 0.0f}, 45.0f};
  renderer_->setColliderShapes(shapes);
  const Image image = render(world, camera);
  renderer_->setColliderShapes({});
  const auto around = [&](Vec3 centre, float half) {
    Rect rect;
    rect.include(project(camera, centre - Vec3{half, half, 0.0f}));
    rect.include(project(camera, centre + Vec3{half, half, 0.0f}));
    return rect;
  };
  const Rect sphere = around(places[0], 0.25f), capsule = around(places[1], 0.15f), mesh = around(places[2], 0.3f);
  EXPECT_GT(countPixels(image, isColliderColour, &sphere), 0.9 * sphere.area()) << "sphere";
  EXPECT_GT(countPixels(image, isColliderColour, &capsule), 0.9 * capsule.area()) << "capsule";
  EXPECT_GT(countPixels(image, isColliderColour, &mesh), 0.9 * mesh.area()) << "mesh";
  const Rect below{0.0f, float(kHeight) - 20.0f, float(kWidth), float(kHeight)};
  EXPECT_GT(countPixels(image, isColliderColour, &below), 0.9 * below.area()) << "the plane under them";
  if (HasFailure()) keepForInspection(image, "collider_shapes");
}

TEST_F(Offscreen, RenderingDoesNotChangeTheSimulation) {
  const drape_scene::Scene scene = loadScene("net.json");
  drape_scene::SceneWorld drawn = drape_scene::buildWorld(scene), plain = drape_scene::buildWorld(scene);
  for (int i = 0; i < 120; ++i) {
    drawn.world.step();
    plain.world.step();
    if (i % 10 == 0) render(drawn.world, sceneCamera(scene));
  }
  const drape::ClothView a = drawn.world.cloth(drawn.cloths[0]), b = plain.world.cloth(plain.cloths[0]);
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    ASSERT_EQ(a.x[k], b.x[k]);
    ASSERT_EQ(a.y[k], b.y[k]);
    ASSERT_EQ(a.z[k], b.z[k]);
  }
}

// --- checkered cloths (UVs from the caller) ---

namespace {

/// A flat square mesh cloth in the plane z = 0 facing +z, x from -1 to 1 and y from 0.5 to 2.5, of
/// cells x cells quads; the UV of vertex (i, j) is uv(i / cells, j / cells), so a mirror or a rotation
/// of the UVs is a change of that function.
struct FlatMesh {
  drape::MeshClothDef def;
  std::vector<float> cornerUvs;
};

template <class Uv>
FlatMesh flatMesh(int cells, Uv uv) {
  FlatMesh mesh;
  const int n = cells + 1;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      mesh.def.positions.push_back(
          {-1.0f + 2.0f * float(i) / float(cells), 0.5f + 2.0f * float(j) / float(cells), 0.0f});
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const int corners[6][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j}, {i + 1, j + 1}, {i, j + 1}};
      for (const auto& c : corners) {
        mesh.def.triangles.push_back(std::uint32_t(c[1] * n + c[0]));
        const std::array<float, 2> t = uv(float(c[0]) / float(cells), float(c[1]) / float(cells));
        mesh.cornerUvs.insert(mesh.cornerUvs.end(), {t[0], t[1]});
      }
    }
  }
  return mesh;
}

drape::WorldDef weightless() {
  drape::WorldDef def = drape::test::makeWorldDef();
  def.gravity = {};
  return def;
}

drape_render::ClothSurface checker(const FlatMesh& mesh, int squares) {
  return {squares, mesh.def.triangles, mesh.cornerUvs};
}

const Camera kFacingCamera{{0.0f, 1.5f, 4.0f}, {0.0f, 1.5f, 0.0f}, 45.0f};

/// Green over red of a pixel: about 0.15 for the crimson cloth, 0.7 for its checker's pale tone
/// (crimson paled towards cream); light and highlights move both, but not across the middle.
double greenShare(const std::uint8_t* p) { return double(p[1]) / std::max<double>(p[0], 1.0); }

/// The tones of the flat mesh (x -1..1, y 0.5..2.5) cut into columns x rows squares, sampled at
/// their centres, by square (a, b) at a + columns * b: true for the saturated tone, false for the
/// pale. The tones are told apart by the midpoint of the green shares seen, so the test fails
/// (spread) unless there are two clearly different tones.
struct Board {
  std::vector<bool> saturated;
  double spread = 0.0;  ///< largest green share minus the smallest
  double midpoint = 0.0;
};

Board board(const Image& image, int columns, int rows) {
  std::vector<double> shares;
  for (int b = 0; b < rows; ++b) {
    for (int a = 0; a < columns; ++a) {
      const Vec3 centre{-1.0f + 2.0f * (float(a) + 0.5f) / float(columns),
                        0.5f + 2.0f * (float(b) + 0.5f) / float(rows), 0.0f};
      const Pixel p = project(kFacingCamera, centre);
      shares.push_back(greenShare(image.at(int(p.x), int(p.y))));
    }
  }
  const auto [low, high] = std::minmax_element(shares.begin(), shares.end());
  Board result{{}, *high - *low, 0.5 * (*low + *high)};
  for (const double share : shares) result.saturated.push_back(share < result.midpoint);
  return result;
}

}  // namespace

TEST_F(Offscreen, CheckeredMeshClothShowsItsUvSquaresInAlternatingTones) {
  const FlatMesh mesh = flatMesh(8, [](float u, float v) { return std::array<float, 2>{u, v}; });
  drape::World world(weightless());
  world.addCloth(mesh.def);
  const Image image = render(world, kFacingCamera, {checker(mesh, 4)});
  const Board squares = board(image, 4, 4);
  EXPECT_GT(squares.spread, 0.3) << "two tones";
  // The square from UV (0, 0) has the cloth's own colour; its neighbours the pale tone, and so on.
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 4; ++a) EXPECT_EQ(squares.saturated[std::size_t(a + 4 * b)], (a + b) % 2 == 0) << a << "," << b;
  // Along the middle of the second row the tone changes at each of the 3 inner edges, and only there.
  int changes = 0;
  const Pixel left = project(kFacingCamera, {-0.98f, 1.25f, 0.0f}),
              right = project(kFacingCamera, {0.98f, 1.25f, 0.0f});
  bool last = greenShare(image.at(int(left.x), int(left.y))) < squares.midpoint;
  for (int x = int(left.x) + 1; x < int(right.x); ++x) {
    const bool tone = greenShare(image.at(x, int(left.y))) < squares.midpoint;
    changes += tone != last;
    last = tone;
  }
  EXPECT_EQ(changes, 3);
  const Image plain = render(world, kFacingCamera);
  const Pixel middle = project(kFacingCamera, {0.0f, 1.5f, 0.0f});
  for (int x = int(left.x) + 1; x < int(right.x); ++x)  // a row through the highlight
    ASSERT_LT(greenShare(plain.at(x, int(middle.y))), squares.midpoint)
        << "without a surface: the cloth's colour alone";
  if (HasFailure()) keepForInspection(image, "checkered_mesh");
}

TEST_F(Offscreen, MirroredOrTurnedUvsTurnTheCheckerWithThem) {
  // Mirrored in u, 4 squares: every square changes tone. Turned a quarter turn (u, v) -> (v, 1 - u):
  // square (a, b) shows square (b, 3 - a), of the other tone too (a + b and b + 3 - a differ by an odd number).
  const FlatMesh mirrored = flatMesh(8, [](float u, float v) { return std::array<float, 2>{1.0f - u, v}; });
  const FlatMesh turned = flatMesh(8, [](float u, float v) { return std::array<float, 2>{v, 1.0f - u}; });
  for (const FlatMesh* mesh : {&mirrored, &turned}) {
    drape::World world(weightless());
    world.addCloth(mesh->def);
    const Board squares = board(render(world, kFacingCamera, {checker(*mesh, 4)}), 4, 4);
    EXPECT_GT(squares.spread, 0.3) << "two tones";
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a)
        EXPECT_EQ(squares.saturated[std::size_t(a + 4 * b)], (a + b) % 2 == 1)
            << a << "," << b << (mesh == &turned ? " turned" : " mirrored");
  }
  // A UV range of 2 (u from 0 to 2) with 2 squares per unit: 4 squares across, 2 up.
  const FlatMesh stretched = flatMesh(8, [](float u, float v) { return std::array<float, 2>{2.0f * u, v}; });
  drape::World world(weightless());
  world.addCloth(stretched.def);
  const Board squares = board(render(world, kFacingCamera, {checker(stretched, 2)}), 4, 2);
  EXPECT_GT(squares.spread, 0.3) << "two tones";
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 4; ++a)
      EXPECT_EQ(squares.saturated[std::size_t(a + 4 * b)], (a + b) % 2 == 0) << a << "," << b << " stretched";
}

TEST_F(Offscreen, CheckeredGridClothTakesItsUvsFromItsParticleGrid) {
  drape::World world(weightless());
  world.addCloth(drape::test::makeCurtain(9, 2.0f, 2.5f, drape::PinPattern::None));  // x -1..1, y 2.5..0.5
  const Image image = render(world, kFacingCamera, {{4, {}, {}}});
  // Particle (i, j) at x = -1 + 2i/8, y = 2.5 - 2j/8 has UV (i/8, j/8): UV square (a, b) counts b from
  // the top, the board's rows from the bottom. Seen from +z the curtain shows its back (it faces -z),
  // in the back's paler tones, the same pattern.
  const Board squares = board(image, 4, 4);
  EXPECT_GT(squares.spread, 0.15) << "two tones";
  for (int row = 0; row < 4; ++row)
    for (int a = 0; a < 4; ++a)
      EXPECT_EQ(squares.saturated[std::size_t(a + 4 * row)], (a + (3 - row)) % 2 == 0) << a << "," << 3 - row;
  if (HasFailure()) keepForInspection(image, "checkered_grid");
}

namespace {

/// A roof: two planes meeting at a ridge along z at x = 0, y = 1.2, sloping down 35 degrees to each
/// side, 2 x cells quads across and cells along. With seam, the ridge's vertices are repeated for
/// the right-hand side, whose UVs are shifted by a whole period of the checker (2 / squares): the
/// same picture, but every ridge vertex has two UVs and is drawn twice. The copies are 0.1 mm below
/// the originals: welded (weld distance 1 mm) they are one particle, not welded (1 micrometre) two.
FlatMesh roof(int cells, bool seam, int squares) {
  FlatMesh mesh;
  const int n = cells + 1;
  const float slope = 35.0f * 3.14159265f / 180.0f;
  auto add = [&](int i, int k, float drop) {  // i from -cells to cells across, k along
    const float s = float(i) / float(cells);
    mesh.def.positions.push_back(
        {0.9f * s, 1.2f - drop - 0.9f * std::abs(s) * std::tan(slope), -0.8f + 1.6f * float(k) / float(cells)});
  };
  for (int k = 0; k < n; ++k)
    for (int i = -cells; i <= cells; ++i) add(i, k, 0.0f);
  const int row = 2 * cells + 1;
  std::vector<std::uint32_t> ridgeCopy(std::size_t(n), 0);
  for (int k = 0; k < n && seam; ++k) {
    ridgeCopy[std::size_t(k)] = std::uint32_t(mesh.def.positions.size());
    add(0, k, 1e-4f);
  }
  auto index = [&](int i, int k) { return std::uint32_t(k * row + (i + cells)); };
  for (int k = 0; k < cells; ++k) {
    for (int i = -cells; i < cells; ++i) {
      const int corners[6][2] = {{i, k}, {i, k + 1}, {i + 1, k + 1}, {i, k}, {i + 1, k + 1}, {i + 1, k}};
      const bool right = i >= 0;  // the quad's cells lie on the right-hand side
      for (const auto& c : corners) {
        std::uint32_t v = index(c[0], c[1]);
        if (seam && right && c[0] == 0) v = ridgeCopy[std::size_t(c[1])];
        mesh.def.triangles.push_back(v);
        const float shift = seam && right ? 2.0f / float(squares) : 0.0f;
        mesh.cornerUvs.insert(mesh.cornerUvs.end(),
                              {0.5f + 0.5f * float(c[0]) / float(cells) + shift, float(c[1]) / float(cells)});
      }
    }
  }
  return mesh;
}

int differingPixels(const Image& a, const Image& b, int threshold) {
  int count = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 3) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
    count += largest > threshold;
  }
  return count;
}

}  // namespace

TEST_F(Offscreen, AUvSeamLeavesNoSeamInTheLighting) {
  const Camera camera{{1.2f, 2.6f, 2.6f}, {0.0f, 1.0f, 0.0f}, 45.0f};
  const int squares = 4;
  const FlatMesh whole = roof(6, /*seam=*/false, squares), seamed = roof(6, /*seam=*/true, squares);
  auto picture = [&](const FlatMesh& mesh, float weldDistance, int* particles) {
    drape::World world(weightless());
    drape::MeshClothDef def = mesh.def;
    def.weldDistance = weldDistance;
    const drape::ClothId id = world.addCloth(def);
    *particles = int(world.cloth(id).x.size());
    return render(world, camera, {checker(mesh, squares)});
  };
  int wholeParticles = 0, weldedParticles = 0, apartParticles = 0;
  const Image reference = picture(whole, 1e-6f, &wholeParticles);
  const Image welded = picture(seamed, 1e-3f, &weldedParticles);  // the repeated ridge vertices become one particle
  ASSERT_EQ(weldedParticles, wholeParticles);
  EXPECT_LT(differingPixels(reference, welded, 6), 20) << "the seam shows in neither checker nor light";
  // Control: not welded, the ridge is two rows of particles, each lit by its own side only, and
  // that shows; so the comparison above can see a lighting seam.
  const Image apart = picture(seamed, 1e-6f, &apartParticles);
  ASSERT_GT(apartParticles, wholeParticles) << "a weld distance of 1 micrometre keeps the copies apart";
  EXPECT_GT(differingPixels(reference, apart, 6), 200);
  if (HasFailure()) {
    keepForInspection(reference, "roof_whole");
    keepForInspection(welded, "roof_welded");
    keepForInspection(apart, "roof_apart");
  }
}

namespace {

/// Share of the cloth's pixels in rect (reddish in plain, the same picture without a checker) that
/// image shows much paler (green well up towards red): the checker's pale squares.
double paleShare(const Image& image, const Image& plain, const Rect& rect) {
  auto reddish = [](const std::uint8_t* p) { return p[0] > 60 && p[0] > 1.15 * p[1] && p[0] > 1.15 * p[2]; };
  auto greenShare = [](const std::uint8_t* p) { return double(p[1]) / std::max<double>(p[0], 1.0); };
  int pale = 0, cloth = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!rect.contains(x, y) || !reddish(plain.at(x, y))) continue;
      ++cloth;
      pale += greenShare(image.at(x, y)) > greenShare(plain.at(x, y)) + 0.15;
    }
  }
  return cloth == 0 ? 0.0 : double(pale) / cloth;
}

}  // namespace

TEST_F(Offscreen, MeshScenesAreDrawnWithTheCheckerTheirScenesAskFor) {
  for (const char* name : {"flag.json", "tablecloth.json", "cape.json"}) {
    const drape_scene::Scene scene = loadScene(name);
    drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
    steps(sceneWorld.world, 30);
    const Camera camera = sceneCamera(scene);
    const Rect rect = clothRect(sceneWorld.world, 0, camera);
    const Image checkered = render(sceneWorld.world, camera, drape_demo::clothSurfaces(scene));
    const Image plain = render(sceneWorld.world, camera);
    const double share = paleShare(checkered, plain, rect);
    EXPECT_GT(share, 0.25) << name << ": about half the cloth is pale squares";
    EXPECT_LT(share, 0.75) << name << ": and about half is not";
    if (HasFailure()) keepForInspection(checkered, std::string("checkered_") + name);
  }
}

// The net scene after 1.5 s against tests/data/net_320x180.png. Mesa's llvmpipe is deterministic
// for the same build, so the tolerance only absorbs rounding differences between Mesa versions; a
// moved camera, a missing object, a changed colour or broken lighting changes far more pixels.
// Regenerate after an intended change with DRAPE_UPDATE_REFERENCE=1 and look at the new image.
TEST_F(Offscreen, NetSceneMatchesTheReferenceImage) {
  const drape_scene::Scene scene = loadScene("net.json");
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  steps(sceneWorld.world, 90);
  const Image image = render(sceneWorld.world, sceneCamera(scene));
  const std::string referencePath = std::string(DRAPE_SOURCE_DIR) + "/tests/data/net_320x180.png";
  if (std::getenv("DRAPE_UPDATE_REFERENCE") != nullptr) {
    std::ofstream(referencePath, std::ios::binary) << drape_render::encodePng(image);
    GTEST_SKIP() << "wrote " << referencePath;
  }
  Image reference;
  std::string error;
  ASSERT_TRUE(drape_render::readImageFile(referencePath, reference, error)) << error;
  ASSERT_EQ(reference.width, image.width);
  ASSERT_EQ(reference.height, image.height);
  double totalDifference = 0.0;
  int differingPixels = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(image.pixels[i + c]) - int(reference.pixels[i + c]));
      totalDifference += d;
      largest = std::max(largest, d);
    }
    differingPixels += largest > 16;
  }
  const double pixelCount = double(image.width) * image.height;
  std::cout << "mean difference " << totalDifference / (3.0 * pixelCount)
            << ", pixels off by more than 16: " << differingPixels << " of " << pixelCount << "\n";
  EXPECT_LT(totalDifference / (3.0 * pixelCount), 1.0) << "mean difference per channel, of 255";
  EXPECT_LT(differingPixels, 0.01 * pixelCount) << "pixels that changed a lot";
  if (HasFailure()) keepForInspection(image, "net_actual");
}
