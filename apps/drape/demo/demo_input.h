#pragma once
/// \file demo_input.h
/// What the keys and the mouse do in the demo: the key table (which the help window prints, so the
/// help cannot disagree with the bindings), the choice of mouse drag, and the small geometry of aiming
/// and dragging. Key codes are GLFW's, but nothing here needs a window, so it is unit-tested.

#include <optional>
#include <span>

#include "drape/math.h"
#include "drape_render/camera.h"

namespace drape_demo {

/// Something a key press asks for.
enum class Action {
  Fire,           ///< fire the selected cannon
  AimLeft,        ///< turn the selected cannon left (held)
  AimRight,       ///< turn the selected cannon right (held)
  AimUp,          ///< raise the selected cannon (held)
  AimDown,        ///< lower the selected cannon (held)
  NextCannon,     ///< select the next cannon
  SpeedUp,        ///< faster shots
  SpeedDown,      ///< slower shots
  BiggerShot,     ///< larger and heavier projectiles (same density)
  SmallerShot,    ///< smaller and lighter projectiles (same density)
  Pause,          ///< pause or resume the simulation
  SingleStep,     ///< one step while paused
  Reset,          ///< rebuild the world from the scene file
  NextScene,      ///< load the next scene of the list
  PreviousScene,  ///< load the previous scene of the list
  SceneByNumber,  ///< load scene k of the list (keys 1 to 9)
  Wireframe,      ///< cloth as lines or shaded
  Shadows,        ///< shadow pass on or off
  Antialiasing,   ///< MSAA off, or 4 samples
  Help,           ///< show or hide the help window
  Switch,         ///< flip the simulation switch of the key (simulation_switches.h: wind, self-collision)
  Quit,           ///< close the window
};

/// One row of the key table.
struct KeyBinding {
  int key = 0;                   ///< GLFW key code
  Action action = Action::Fire;  ///< what it does
  bool held = false;             ///< acts every frame while held (aiming) instead of once per press
  const char* keyName = "";      ///< as the help window shows it ("Space"); empty for a second key of a row
  const char* description = "";  ///< what it does, in words
};

/// Every key binding, in the order the help window lists them.
std::span<const KeyBinding> keyBindings();

/// The binding of a GLFW key; none when the key is unbound. Keys 1 to 9 give SceneByNumber.
const KeyBinding* findKeyBinding(int key);

/// Scene index (0 to 8) of a number key; -1 for any other key.
int sceneNumberOfKey(int key);

/// A mouse binding, for the help window.
struct MouseBinding {
  const char* gesture = "";      ///< "Left drag on cloth"
  const char* description = "";  ///< what it does
};

/// Every mouse binding, in the order the help window lists them.
std::span<const MouseBinding> mouseBindings();

/// What a mouse drag does.
enum class DragMode {
  None,   ///< no drag
  Orbit,  ///< turn the camera about its target
  Pan,    ///< move the camera's target in the view plane
  Grab,   ///< move the grabbed cloth particle
};

/// Mouse buttons, as GLFW numbers them.
enum class MouseButton { Left = 0, Right = 1, Middle = 2 };

/// The drag a button press starts: left on cloth grabs it, left elsewhere or right orbits, middle or
/// shift with left or right pans.
DragMode dragModeForPress(MouseButton button, bool shift, bool overCloth);

/// Camera turn for a mouse move of (dx, dy) pixels: radians of yaw and pitch. The scene follows the
/// cursor as if turned by hand: dragging right moves the eye left, dragging down raises it.
struct OrbitDelta {
  float yaw = 0.0f;    ///< radians
  float pitch = 0.0f;  ///< radians
};
/// Orbit angles for a drag of dx, dy pixels (y down, as GLFW reports the cursor).
OrbitDelta orbitDeltaForDrag(double dx, double dy);

/// Pan of the camera for a drag of dx, dy pixels in a window heightPixels tall: fractions of the
/// camera distance to the right and up, so the scene follows the cursor.
struct PanDelta {
  float right = 0.0f;  ///< fraction of the distance
  float up = 0.0f;     ///< fraction of the distance
};
/// Pan for a drag of dx, dy pixels (y down) with the given vertical field of view.
PanDelta panDeltaForDrag(double dx, double dy, int heightPixels, float fovDegrees);

/// Zoom factor for a wheel movement (positive: towards the target).
float zoomFactorForScroll(double scrollY);

/// Normalised device coordinates of a cursor position in a window of width x height (window
/// coordinates, y down): x and y in [-1, 1], y up, as drape_render::cameraRay takes them.
struct Ndc {
  float x = 0.0f;  ///< -1 at the left edge, 1 at the right
  float y = 0.0f;  ///< -1 at the bottom edge, 1 at the top
};
/// The cursor position in normalised device coordinates.
Ndc cursorToNdc(double cursorX, double cursorY, int width, int height);

/// Where a ray meets the plane through point with normal; none when the ray is parallel to the plane
/// or meets it behind its origin. The dragged particle follows the cursor in the plane through it
/// that faces the camera.
std::optional<drape::Vec3> intersectPlane(const drape_render::Ray& ray, drape::Vec3 point, drape::Vec3 normal);

/// Yaw and pitch of an aim, radians, as drape::aimDirection takes them.
struct AimAngles {
  float yaw = 0.0f;    ///< about +y, 0 = towards -z
  float pitch = 0.0f;  ///< above the horizontal plane
};
/// The angles of a (non-zero) direction: drape::aimDirection(angles) points the same way.
AimAngles aimAnglesOf(drape::Vec3 direction);

/// Turning rate of the cannon while an arrow key is held, radians per second.
inline constexpr float kAimRadiansPerSecond = 0.8f;
/// Highest and lowest pitch the arrow keys reach, radians (short of straight up or down, where yaw is
/// undefined).
inline constexpr float kMaxAimPitch = 1.5f;

/// The aim after holding the aim keys for seconds: yawSign 1 turns left (yaw grows: from -z towards
/// -x), -1 right, 0 not at all; pitchSign 1 raises, -1 lowers. Pitch is kept within kMaxAimPitch.
AimAngles turnAim(AimAngles aim, int yawSign, int pitchSign, double seconds);

}  // namespace drape_demo
