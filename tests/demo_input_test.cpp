// The demo's key table, drag choice and the geometry of aiming and dragging (no window needed).

#include "demo_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "drape/projectile.h"

namespace {

using namespace drape_demo;

TEST(DemoInput, EveryKeyIsBoundOnce) {
  std::set<int> keys;
  for (const KeyBinding& binding : keyBindings()) EXPECT_TRUE(keys.insert(binding.key).second) << binding.key;
}

/// The help row a binding is listed under: itself when it has a key name, else the named row above.
const KeyBinding& helpRowOf(const KeyBinding& binding) {
  const KeyBinding* row = &binding;
  while (row->keyName[0] == '\0' && row != keyBindings().data()) --row;
  return *row;
}

TEST(DemoInput, EveryActionHasAKeyAndAHelpLine) {
  for (int action = 0; action <= static_cast<int>(Action::Quit); ++action) {
    int bindings = 0;
    for (const KeyBinding& binding : keyBindings()) {
      if (static_cast<int>(binding.action) != action) continue;
      ++bindings;
      const KeyBinding& row = helpRowOf(binding);
      EXPECT_NE(row.keyName[0], '\0') << "action " << action;
      EXPECT_NE(row.description[0], '\0') << "action " << action;
    }
    EXPECT_GT(bindings, 0) << "action " << action;
  }
}

TEST(DemoInput, TheDocumentedKeysDoWhatTheySay) {
  EXPECT_EQ(findKeyBinding(GLFW_KEY_SPACE)->action, Action::Fire);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_TAB)->action, Action::NextCannon);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_P)->action, Action::Pause);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_N)->action, Action::SingleStep);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_R)->action, Action::Reset);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_W)->action, Action::Wireframe);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_H)->action, Action::Help);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_EQUAL)->action, Action::SpeedUp);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_MINUS)->action, Action::SpeedDown);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_RIGHT_BRACKET)->action, Action::BiggerShot);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_LEFT_BRACKET)->action, Action::SmallerShot);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_PAGE_DOWN)->action, Action::NextScene);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_PAGE_UP)->action, Action::PreviousScene);
  EXPECT_TRUE(findKeyBinding(GLFW_KEY_LEFT)->held);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_Q), nullptr);
  EXPECT_EQ(sceneNumberOfKey(GLFW_KEY_1), 0);
  EXPECT_EQ(sceneNumberOfKey(GLFW_KEY_9), 8);
  EXPECT_EQ(sceneNumberOfKey(GLFW_KEY_0), -1);
  EXPECT_EQ(findKeyBinding(GLFW_KEY_5)->action, Action::SceneByNumber);
}

TEST(DemoInput, LeftPressOnClothGrabsElseOrbitsAndMiddleOrShiftPans) {
  EXPECT_EQ(dragModeForPress(MouseButton::Left, false, true), DragMode::Grab);
  EXPECT_EQ(dragModeForPress(MouseButton::Left, false, false), DragMode::Orbit);
  EXPECT_EQ(dragModeForPress(MouseButton::Right, false, true), DragMode::Orbit);
  EXPECT_EQ(dragModeForPress(MouseButton::Middle, false, false), DragMode::Pan);
  EXPECT_EQ(dragModeForPress(MouseButton::Left, true, true), DragMode::Pan);
}

TEST(DemoInput, CursorCornersMapToNdcCorners) {
  const Ndc topLeft = cursorToNdc(0, 0, 1280, 720);
  EXPECT_FLOAT_EQ(topLeft.x, -1.0f);
  EXPECT_FLOAT_EQ(topLeft.y, 1.0f);
  const Ndc centre = cursorToNdc(640, 360, 1280, 720);
  EXPECT_FLOAT_EQ(centre.x, 0.0f);
  EXPECT_FLOAT_EQ(centre.y, 0.0f);
  const Ndc bottomRight = cursorToNdc(1280, 720, 1280, 720);
  EXPECT_FLOAT_EQ(bottomRight.x, 1.0f);
  EXPECT_FLOAT_EQ(bottomRight.y, -1.0f);
}

TEST(DemoInput, ARayMeetsThePlaneFacingIt) {
  const drape_render::Ray ray{{0, 0, 10}, {0, 0, -1}};
  const std::optional<drape::Vec3> hit = intersectPlane(ray, {1, 2, 3}, {0, 0, 1});
  ASSERT_TRUE(hit.has_value());
  EXPECT_FLOAT_EQ(hit->z, 3.0f);
  EXPECT_FLOAT_EQ(hit->x, 0.0f);
  EXPECT_FALSE(intersectPlane(ray, {0, 0, 20}, {0, 0, 1}).has_value());  // behind the eye
  EXPECT_FALSE(intersectPlane(ray, {0, 0, 0}, {1, 0, 0}).has_value());   // parallel
}

TEST(DemoInput, AimAnglesInvertAimDirection) {
  for (const float yaw : {-3.0f, -1.0f, 0.0f, 0.5f, 2.5f}) {
    for (const float pitch : {-1.2f, 0.0f, 0.36f, 1.4f}) {
      const AimAngles angles = aimAnglesOf(drape::aimDirection(yaw, pitch) * 3.0f);
      EXPECT_NEAR(angles.yaw, yaw, 1e-5f);
      EXPECT_NEAR(angles.pitch, pitch, 1e-5f);
    }
  }
}

TEST(DemoInput, HeldAimKeysTurnAtAFixedRateWithinLimits) {
  AimAngles aim = turnAim({}, 1, 1, 0.5);
  EXPECT_NEAR(aim.yaw, 0.5f * kAimRadiansPerSecond, 1e-6f);
  EXPECT_NEAR(aim.pitch, 0.5f * kAimRadiansPerSecond, 1e-6f);
  // Turning left (yaw grows) aims towards -x.
  EXPECT_LT(drape::aimDirection(aim.yaw, 0.0f).x, 0.0f);
  aim = turnAim(aim, 0, 1, 100.0);
  EXPECT_FLOAT_EQ(aim.pitch, kMaxAimPitch);
  aim = turnAim({3.0f, 0.0f}, 1, 0, 1.0);
  EXPECT_LE(aim.yaw, std::numbers::pi_v<float>);
  EXPECT_GE(aim.yaw, -std::numbers::pi_v<float>);
}

TEST(DemoInput, DragsMoveTheCameraTheNaturalWay) {
  EXPECT_LT(orbitDeltaForDrag(100, 0).yaw, 0.0f);    // right: the eye moves left (yaw 0 is +z, +x is +yaw)
  EXPECT_GT(orbitDeltaForDrag(0, 100).pitch, 0.0f);  // down (y grows): the eye rises
  const PanDelta pan = panDeltaForDrag(0, 360, 720, 90.0f);
  EXPECT_NEAR(pan.up, 1.0f, 1e-5f);  // half the view height at 90 degrees is one distance
  EXPECT_LT(zoomFactorForScroll(1.0), 1.0f);
  EXPECT_GT(zoomFactorForScroll(-1.0), 1.0f);
}

}  // namespace
