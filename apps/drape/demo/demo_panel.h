#pragma once
/// \file demo_panel.h
/// The demo's Dear ImGui windows: the panel (statistics and live controls of the simulation) and the
/// help window (every key and mouse binding, from the tables of demo_input.h). The panel edits plain
/// values and says what changed; the app applies the changes to the world, so nothing here touches
/// the simulation.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "demo_input.h"
#include "drape/cloth_def.h"
#include "drape/ids.h"
#include "drape/projectile.h"
#include "drape/world_def.h"

namespace drape_demo {

/// The constraint settings of one cloth, as the panel edits them.
struct ClothControls {
  std::string name;                                             ///< the cloth's name in the scene
  drape::ClothId cloth;                                         ///< its handle in the world
  bool built[drape::kConstraintKindCount] = {};                 ///< families the cloth has (others cannot be edited)
  drape::ConstraintParams params[drape::kConstraintKindCount];  ///< by ConstraintKind
};

/// Everything the panel can change, starting from the scene's settings.
struct Controls {
  drape::SolverSettings solver;  ///< iterations, substeps, tolerance
  drape::Vec3 gravity;           ///< m/s^2
  drape::Vec3 wind;              ///< pressure, N/m^2 (WorldDef::wind)
  drape::Vec3 windVelocity;      ///< the air's mean wind, m/s (WorldDef::air)
  float gusts = 0.0f;            ///< the air's gust amplitude, a fraction of the mean wind speed
  float damping = 0.0f;          ///< 1/s
  /// The scene's air (WorldDef::air as the file gives it), which the wind switch turns back on.
  std::optional<drape::AirDef> sceneAir;
  bool windOn = true;                 ///< wind switch: air and wind pressure act (simulation_switches.h)
  bool selfCollisionOn = false;       ///< self-collision switch: every cloth collides with itself and the others
  bool tearingOn = true;              ///< tearing switch: cloths that can tear do (World::setTearing)
  std::vector<ClothControls> cloths;  ///< in scene order
  int selectedCannon = 0;             ///< index of the cannon the keys and sliders act on
  drape::LaunchParams launch;         ///< the selected cannon's shots
  AimAngles aim;                      ///< the selected cannon's aim
  bool paused = false;                ///< simulation stopped
  bool wireframe = false;             ///< cloth drawn as lines
  bool shadows = true;                ///< shadow pass
  int msaaSamples = 0;                ///< anti-aliasing samples per pixel: 0 (off), 2, 4 or 8
  bool showHelp = true;               ///< help window open
};

/// What the panel shows but does not edit.
struct Readout {
  double framesPerSecond = 0.0;              ///< smoothed over the last half second or so
  double simulationMsPerStep = 0.0;          ///< wall time of one step, milliseconds, same window
  int particles = 0;                         ///< over all cloths
  int constraints = 0;                       ///< distance constraints over all cloths and kinds
  int liveSpheres = 0;                       ///< projectiles and placed spheres still simulated
  double simulatedSeconds = 0.0;             ///< world time
  std::int64_t steps = 0;                    ///< steps taken
  double behindSeconds = 0.0;                ///< wall time the step clock dropped (slow frames)
  std::span<const std::string> cannonNames;  ///< the scene's cannons, by index (empty: none)
  bool fixedStepsPerFrame = false;           ///< --steps-per-frame: the clock is not the wall clock
  std::span<const std::string> sceneLabels;  ///< the scene menu
  int sceneIndex = -1;                       ///< the current scene in that menu; -1 if not listed
  const std::string* message = nullptr;      ///< a notice to show (non-finite state, load error); may be empty
};

/// Bits of PanelResult::changes.
enum PanelChange : std::uint32_t {
  kChangedSolver = 1u << 0,       ///< Controls::solver
  kChangedForces = 1u << 1,       ///< gravity, wind (velocity, gusts or pressure) or damping
  kChangedConstraints = 1u << 2,  ///< some ClothControls::params
  kChangedLaunch = 1u << 3,       ///< Controls::launch
  kChangedAim = 1u << 4,          ///< Controls::aim
  kChangedCannon = 1u << 5,       ///< Controls::selectedCannon
  kChangedPause = 1u << 6,        ///< Controls::paused
  kRequestFire = 1u << 7,         ///< the Fire button
  kRequestStep = 1u << 8,         ///< the Step button
  kRequestReset = 1u << 9,        ///< the Reset button
  kRequestScene = 1u << 10,       ///< a scene chosen in the menu: PanelResult::scene
  kChangedSwitches = 1u << 11,    ///< a flag of simulationSwitches() (simulation_switches.h)
};

/// What the user did in the panel this frame.
struct PanelResult {
  std::uint32_t changes = 0;  ///< PanelChange bits
  int scene = -1;             ///< with kRequestScene: index in Readout::sceneLabels
};

/// Draws the panel (inside an ImGui frame) and returns what changed.
PanelResult drawPanel(Controls& controls, const Readout& readout);

/// Draws the help window while open is true (its close button clears it).
void drawHelpWindow(bool& open);

}  // namespace drape_demo
