#include "demo_input.h"

#include <algorithm>
#include <cmath>
#include <numbers>

// Only the key codes are needed; no GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace drape_demo {
namespace {

/// Radians of camera turn per pixel of drag: a drag across a 1280-pixel window is about a full turn.
constexpr double kOrbitRadiansPerPixel = 0.005;
/// Zoom per wheel notch: 10 % closer or farther.
constexpr float kZoomPerNotch = 0.9f;

// Rows with an empty keyName are second keys of the row above (the help window shows each row once).
constexpr KeyBinding kKeyBindings[] = {
    {GLFW_KEY_SPACE, Action::Fire, false, "Space", "fire the selected cannon"},
    {GLFW_KEY_LEFT, Action::AimLeft, true, "Left / Right", "turn the selected cannon"},
    {GLFW_KEY_RIGHT, Action::AimRight, true, "", ""},
    {GLFW_KEY_UP, Action::AimUp, true, "Up / Down", "raise or lower the selected cannon"},
    {GLFW_KEY_DOWN, Action::AimDown, true, "", ""},
    {GLFW_KEY_TAB, Action::NextCannon, false, "Tab", "select the next cannon"},
    {GLFW_KEY_EQUAL, Action::SpeedUp, false, "+ / -", "muzzle speed up or down by 1 m/s"},
    {GLFW_KEY_KP_ADD, Action::SpeedUp, false, "", ""},
    {GLFW_KEY_MINUS, Action::SpeedDown, false, "", ""},
    {GLFW_KEY_KP_SUBTRACT, Action::SpeedDown, false, "", ""},
    {GLFW_KEY_RIGHT_BRACKET, Action::BiggerShot, false, "] / [", "bigger or smaller projectiles (same density)"},
    {GLFW_KEY_LEFT_BRACKET, Action::SmallerShot, false, "", ""},
    {GLFW_KEY_P, Action::Pause, false, "P", "pause or resume"},
    {GLFW_KEY_N, Action::SingleStep, false, "N", "one step (while paused)"},
    {GLFW_KEY_R, Action::Reset, false, "R", "reset: rebuild the world from the scene file"},
    {GLFW_KEY_PAGE_DOWN, Action::NextScene, false, "PageDown / PageUp", "next or previous scene"},
    {GLFW_KEY_PAGE_UP, Action::PreviousScene, false, "", ""},
    {GLFW_KEY_1, Action::SceneByNumber, false, "1 ... 9", "scene 1 to 9 of the list"},
    {GLFW_KEY_2, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_3, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_4, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_5, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_6, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_7, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_8, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_9, Action::SceneByNumber, false, "", ""},
    {GLFW_KEY_W, Action::Wireframe, false, "W", "wireframe cloth on or off"},
    {GLFW_KEY_S, Action::Shadows, false, "S", "shadows on or off"},
    {GLFW_KEY_M, Action::Antialiasing, false, "M", "anti-aliasing (4x MSAA) on or off"},
    {GLFW_KEY_H, Action::Help, false, "H", "show or hide this help"},
    // Switches of the simulation (simulation_switches.cpp), also checkboxes in the panel.
    {GLFW_KEY_A, Action::Switch, false, "A", "wind on or off: the scene's air and wind pressure"},
    {GLFW_KEY_C, Action::Switch, false, "C", "self-collision on or off, for every cloth"},
    {GLFW_KEY_T, Action::Switch, false, "T", "tearing on or off, for every cloth that can tear"},
    {GLFW_KEY_ESCAPE, Action::Quit, false, "Esc", "quit"},
};

constexpr MouseBinding kMouseBindings[] = {
    {"Left drag on cloth", "grab a particle and drag it (in the plane facing the camera)"},
    {"Left drag elsewhere, right drag", "orbit the camera"},
    {"Middle drag, Shift + drag", "pan the camera"},
    {"Wheel", "zoom"},
};

}  // namespace

std::span<const KeyBinding> keyBindings() { return kKeyBindings; }

const KeyBinding* findKeyBinding(int key) {
  for (const KeyBinding& binding : kKeyBindings) {
    if (binding.key == key) return &binding;
  }
  return nullptr;
}

int sceneNumberOfKey(int key) { return key >= GLFW_KEY_1 && key <= GLFW_KEY_9 ? key - GLFW_KEY_1 : -1; }

std::span<const MouseBinding> mouseBindings() { return kMouseBindings; }

DragMode dragModeForPress(MouseButton button, bool shift, bool overCloth) {
  if (button == MouseButton::Middle || shift) return DragMode::Pan;
  if (button == MouseButton::Left && overCloth) return DragMode::Grab;
  return DragMode::Orbit;
}

OrbitDelta orbitDeltaForDrag(double dx, double dy) {
  // The scene follows the cursor, as if turned by hand: dragging right shows its left side (the eye
  // moves left), dragging down shows its top (the eye rises).
  return {static_cast<float>(-dx * kOrbitRadiansPerPixel), static_cast<float>(dy * kOrbitRadiansPerPixel)};
}

PanDelta panDeltaForDrag(double dx, double dy, int heightPixels, float fovDegrees) {
  // The view is 2 tan(fov / 2) distances tall at the target, so this keeps the target under the cursor.
  const double viewHeight = 2.0 * std::tan(0.5 * double{fovDegrees} * std::numbers::pi / 180.0);
  const double perPixel = viewHeight / std::max(1, heightPixels);
  return {static_cast<float>(-dx * perPixel), static_cast<float>(dy * perPixel)};
}

float zoomFactorForScroll(double scrollY) { return std::pow(kZoomPerNotch, static_cast<float>(scrollY)); }

Ndc cursorToNdc(double cursorX, double cursorY, int width, int height) {
  const double w = std::max(1, width);
  const double h = std::max(1, height);
  return {static_cast<float>(2.0 * cursorX / w - 1.0), static_cast<float>(1.0 - 2.0 * cursorY / h)};
}

std::optional<drape::Vec3> intersectPlane(const drape_render::Ray& ray, drape::Vec3 point, drape::Vec3 normal) {
  const float facing = drape::dot(ray.direction, normal);
  if (std::fabs(facing) < 1e-6f) return std::nullopt;
  const float along = drape::dot(point - ray.origin, normal) / facing;
  if (!(along > 0.0f)) return std::nullopt;
  return ray.origin + ray.direction * along;
}

AimAngles aimAnglesOf(drape::Vec3 direction) {
  // Inverse of drape::aimDirection: (-sin(yaw) cos(pitch), sin(pitch), -cos(yaw) cos(pitch)).
  const float horizontal = std::hypot(direction.x, direction.z);
  // + 0.0f turns the -0 of atan2(-0, 1) into 0, which the panel would show as "-0 deg".
  return {std::atan2(-direction.x, -direction.z) + 0.0f, std::atan2(direction.y, horizontal)};
}

AimAngles turnAim(AimAngles aim, int yawSign, int pitchSign, double seconds) {
  const auto turn = static_cast<float>(kAimRadiansPerSecond * seconds);
  aim.yaw += static_cast<float>(yawSign) * turn;
  // Kept within [-pi, pi], the range of aimAnglesOf and of the panel's slider.
  constexpr auto pi = std::numbers::pi_v<float>;
  if (aim.yaw > pi) aim.yaw -= 2.0f * pi;
  if (aim.yaw < -pi) aim.yaw += 2.0f * pi;
  aim.pitch = std::clamp(aim.pitch + static_cast<float>(pitchSign) * turn, -kMaxAimPitch, kMaxAimPitch);
  return aim;
}

}  // namespace drape_demo
