#pragma once
/// \file demo_app.h
/// The interactive demo: a GLFW window with an OpenGL 3.3 core context, the world drawn by
/// drape_render::Renderer, Dear ImGui on top, the simulation stepped at the scene's fixed time step by
/// a StepClock. The command line (apps/drape/demo_command.cpp) validates the options and the scene and
/// decides what to do when there is no display.

#include <cstdint>
#include <string>

#include "drape_scene/scene_file.h"

namespace drape_demo {

/// How the demo runs, validated by the caller.
struct DemoOptions {
  std::string scenesDirectory;   ///< where the scene menu and PageUp / PageDown find scenes
  std::int64_t frames = 0;       ///< exit after this many frames; 0: run until the window is closed
  double autofireSeconds = 0.0;  ///< fire every cannon each this many simulated seconds, from t = 0; 0: off
  /// Deterministic mode: exactly this many steps every frame instead of the wall clock; 0: off.
  int stepsPerFrame = 0;
  std::string dumpPath;  ///< on exit, write the `drape run --dump` document here; empty: no dump
  int width = 1280;      ///< window width, screen coordinates
  int height = 720;      ///< window height, screen coordinates
  bool vsync = true;     ///< wait for the display's refresh when swapping
  /// Anti-aliasing samples per pixel (0: off); -1: 4, or 0 when the GL renderer is a software
  /// rasteriser (llvmpipe, softpipe), where 4x MSAA halves the frame rate. The panel and M change it.
  int msaaSamples = -1;
};

/// How the demo ended.
enum class DemoEnd {
  Closed,     ///< the window was closed, Esc pressed, or the --frames count reached
  RunFailed,  ///< the state became non-finite (with --frames), the renderer or the dump failed
  NoDisplay,  ///< no window could be opened (no display, no OpenGL 3.3 core): nothing was simulated
};

/// Measurements of the whole run, for `--report-fps`.
struct DemoReport {
  std::string scenePath;             ///< the scene shown at the end
  std::int64_t frames = 0;           ///< frames drawn
  double seconds = 0.0;              ///< wall time from the first frame to the last
  std::int64_t steps = 0;            ///< simulation steps taken
  double simulationMsPerStep = 0.0;  ///< mean wall time of one step, milliseconds
  std::string renderer;              ///< GL_RENDERER of the window's context
  int width = 0;                     ///< framebuffer width at the end, pixels
  int height = 0;                    ///< framebuffer height at the end, pixels
  int msaaSamples = 0;               ///< anti-aliasing samples per pixel at the end (0: off)
  // What the world does at the end, as the switches left it (a test presses their keys in a window).
  int cloths = 0;          ///< cloths in the world
  int selfColliding = 0;   ///< of them, those with self-collision on (World::selfCollision)
  int tearing = 0;         ///< those that tear now (World::tearing)
  bool air = false;        ///< whether the world has air (WorldDef::air; the wind switch removes it)
  std::int64_t grabs = 0;  ///< particles grabbed with the mouse during the run
};

/// The end of a demo run.
struct DemoOutcome {
  DemoEnd end = DemoEnd::Closed;  ///< how it ended
  std::string message;            ///< why, for RunFailed and NoDisplay (without a "drape: " prefix)
  DemoReport report;              ///< what was measured (empty for NoDisplay)
};

/// Opens the window on scene and runs the demo until it ends. The scene must come from
/// drape_scene::loadSceneFile (the path in it is the one reset and the menu use).
DemoOutcome runDemo(const DemoOptions& options, drape_scene::Scene scene);

}  // namespace drape_demo
