#include "demo_app.h"

// GLFW must not include a GL header: the renderer loads GL through libepoxy, and ImGui's backend
// through its own loader.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cloth_surfaces.h"
#include "collider_shapes.h"
#include "demo_input.h"
#include "demo_panel.h"
#include "drape/world.h"
#include "drape_render/camera.h"
#include "drape_render/picking.h"
#include "drape_render/render_target.h"
#include "drape_render/renderer.h"
#include "drape_scene/dump.h"
#include "drape_scene/output_file.h"
#include "drape_scene/scene_world.h"
#include "particle_drag.h"
#include "scene_list.h"
#include "simulation_switches.h"
#include "step_clock.h"

namespace drape_demo {
namespace {

using Clock = std::chrono::steady_clock;

/// Most steps one frame takes, and most unsimulated wall time carried over, when the wall clock sets
/// the pace: a slow frame then slows the simulation down instead of making the next frame slower.
constexpr int kMaxStepsPerFrame = 4;
constexpr double kMaxBacklogSeconds = 0.25;
/// How often the panel's frame rate and step time are refreshed, seconds.
constexpr double kReadoutSeconds = 0.5;
/// Muzzle speed change per + or - press, m/s.
constexpr float kSpeedPerPress = 1.0f;
/// Radius factor per ] or [ press; the mass follows with its cube (same density).
constexpr float kRadiusPerPress = 1.1f;
/// A particle is grabbed when the ray passes this close to it, as a fraction of the camera distance
/// (so the reach on screen does not depend on the zoom), but never closer than kMinPickMetres.
constexpr float kPickFractionOfDistance = 0.015f;
constexpr float kMinPickMetres = 0.03f;

/// The GLFW error of the last failed call, for the "no display" message.
std::string& lastGlfwError() {
  static std::string error;
  return error;
}

void recordGlfwError(int /*code*/, const char* description) { lastGlfwError() = description; }

/// glfwInit and glfwTerminate, paired.
class GlfwLibrary {
 public:
  GlfwLibrary() : ok_(glfwInit() == GLFW_TRUE) {}
  ~GlfwLibrary() {
    if (ok_) glfwTerminate();
  }
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
  bool ok() const { return ok_; }

 private:
  bool ok_;
};

/// A window with a current OpenGL 3.3 core context, or none.
class Window {
 public:
  /// No MSAA on the window itself: with anti-aliasing the scene is drawn into a RenderTarget with the
  /// samples the panel asks for and copied in, so the samples can change while running; without, it
  /// is drawn straight into the window (a copy costs about 2.5 ms in software). ImGui draws into the
  /// window.
  Window(int width, int height, const char* title) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (window_ != nullptr) glfwMakeContextCurrent(window_);
  }
  ~Window() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

/// Dear ImGui's context and its GLFW and OpenGL 3 backends, set up and torn down in order.
class ImGuiLayer {
 public:
  /// Installs ImGui's GLFW callbacks, which chain to those the window already has.
  explicit ImGuiLayer(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // No imgui.ini: the demo runs from the repository and from tests; it must not leave files behind.
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ok_ = ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiLayer() {
    if (ok_) ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

/// One scene's world and the record of its spheres for the dump.
struct Session {
  drape_scene::Scene scene;
  drape_scene::SceneWorld sceneWorld;
  drape_scene::SphereHistory history;
  int particles = 0;    // over all cloths; fixed once built
  int constraints = 0;  // over all cloths and kinds
  std::vector<std::string> cannonNames;

  explicit Session(drape_scene::Scene loaded)
      : scene(std::move(loaded)), sceneWorld(drape_scene::buildWorld(scene)), history(scene, sceneWorld) {
    const drape::World& built = sceneWorld.world;
    for (int i = 0; i < built.clothCount(); ++i) {
      const drape::ClothCounts counts = built.clothCounts(built.clothId(i));
      particles += counts.particles;
      for (const int count : counts.constraints) constraints += count;
    }
    for (const drape_scene::NamedCannon& cannon : scene.cannons) cannonNames.push_back(cannon.name);
  }
  drape::World& world() { return sceneWorld.world; }
};

/// Frame and step times since the panel's numbers were last refreshed.
struct ReadoutWindow {
  int frames = 0;
  int steps = 0;
  double frameSeconds = 0.0;
  double stepSeconds = 0.0;
};

class DemoApp {
 public:
  DemoApp(const DemoOptions& options, drape_scene::Scene scene)
      : options_(options),
        clock_(StepClock::Settings{double{scene.world.timestep}, kMaxStepsPerFrame, kMaxBacklogSeconds,
                                   options.stepsPerFrame}),
        scenes_(listScenes(options.scenesDirectory)),
        session_(std::make_unique<Session>(std::move(scene))) {
    for (const std::string& path : scenes_) sceneLabels_.push_back(sceneLabel(path));
    sceneIndex_ = findScene(scenes_, session_->scene.path);
  }

  DemoOutcome run() {
    glfwSetErrorCallback(recordGlfwError);
    GlfwLibrary glfw;
    if (!glfw.ok()) return noDisplay("cannot initialise GLFW");
    Window window(options_.width, options_.height, "drape demo");
    if (window.get() == nullptr) return noDisplay("cannot open an OpenGL 3.3 core window");
    window_ = window.get();
    glfwSwapInterval(options_.vsync ? 1 : 0);
    installCallbacks();
    // The renderer and ImGui own GL objects of this context: they go before the window does.
    drape_render::Renderer renderer;
    if (!renderer.error().empty()) return failed("renderer: " + renderer.error());
    renderer_ = &renderer;
    drape_render::RenderTarget target;
    target_ = &target;
    controls_.msaaSamples = options_.msaaSamples >= 0 ? options_.msaaSamples : defaultSamples();
    ImGuiLayer imgui(window_);
    if (!imgui.ok()) return failed("ImGui's OpenGL 3 backend did not initialise");
    startSession(/*newCamera=*/true);
    const DemoOutcome outcome = loop();
    renderer_ = nullptr;
    target_ = nullptr;
    window_ = nullptr;
    return outcome;
  }

  /// 4x MSAA, unless the rasteriser is software: there it costs more than the rest of the frame.
  static int defaultSamples() {
    const std::string name = drape_render::Renderer::rendererName();
    for (const char* software : {"llvmpipe", "softpipe", "swrast"})
      if (name.find(software) != std::string::npos) return 0;
    return 4;
  }

 private:
  // ----- outcome -----

  DemoOutcome noDisplay(const char* what) const {
    DemoOutcome outcome;
    outcome.end = DemoEnd::NoDisplay;
    outcome.message = std::string(what) + (lastGlfwError().empty() ? "" : " (" + lastGlfwError() + ")");
    return outcome;
  }

  DemoOutcome failed(std::string message) const {
    DemoOutcome outcome = finished();
    outcome.end = DemoEnd::RunFailed;
    outcome.message = std::move(message);
    return outcome;
  }

  DemoOutcome finished() const {
    DemoOutcome outcome;
    DemoReport& report = outcome.report;
    report.scenePath = session_->scene.path;
    report.frames = frames_;
    report.seconds = runSeconds_;
    report.steps = totalSteps_;
    report.simulationMsPerStep = totalSteps_ > 0 ? 1000.0 * totalStepSeconds_ / double(totalSteps_) : 0.0;
    report.renderer = renderer_ != nullptr ? drape_render::Renderer::rendererName() : "";
    if (window_ != nullptr) glfwGetFramebufferSize(window_, &report.width, &report.height);
    report.msaaSamples = controls_.msaaSamples;
    const drape::World& world = session_->sceneWorld.world;
    report.cloths = world.clothCount();
    for (int i = 0; i < world.clothCount(); ++i) {
      report.selfColliding += world.selfCollision(world.clothId(i)) ? 1 : 0;
      report.tearing += world.tearing(world.clothId(i)) ? 1 : 0;
    }
    report.air = world.def().air.has_value();
    report.grabs = grabs_;
    return outcome;
  }

  /// The end of the run: the dump, if asked for, unless the state is unusable.
  DemoOutcome finish() {
    if (nonFinite_) return failed(nonFiniteMessage_);
    if (!options_.dumpPath.empty()) {
      const std::string error = drape_scene::writeFileAtomically(
          options_.dumpPath, drape_scene::dumpText(session_->scene, session_->sceneWorld, session_->history));
      if (!error.empty()) return failed(error);
    }
    return finished();
  }

  // ----- the loop -----

  DemoOutcome loop() {
    const Clock::time_point start = Clock::now();
    Clock::time_point last = start;
    while (!glfwWindowShouldClose(window_) && (options_.frames == 0 || frames_ < options_.frames)) {
      glfwPollEvents();
      const Clock::time_point now = Clock::now();
      const double frameSeconds = std::chrono::duration<double>(now - last).count();
      last = now;
      applyHeldKeys(frameSeconds);
      updateDrag();
      simulateFrame(frameSeconds);
      // Unattended runs (--frames) cannot wait for someone to press R.
      if (nonFinite_ && options_.frames > 0) break;
      drawFrame();
      glfwSwapBuffers(window_);
      ++frames_;
      readout_.frames += 1;
      readout_.frameSeconds += frameSeconds;
      refreshReadout();
    }
    runSeconds_ = std::chrono::duration<double>(Clock::now() - start).count();
    return finish();
  }

  void simulateFrame(double frameSeconds) {
    int steps = 0;
    if (controls_.paused) {
      clock_.discardBacklog();  // no burst of catch-up steps on resume
      steps = singleStepRequested_ ? 1 : 0;
    } else {
      steps = clock_.advance(frameSeconds);
    }
    singleStepRequested_ = false;
    for (int i = 0; i < steps && !nonFinite_; ++i) stepOnce();
  }

  void stepOnce() {
    drape::World& world = session_->world();
    if (grab_) grab_->beforeStep(world);
    autofire();
    const Clock::time_point start = Clock::now();
    const drape::StepResult result = drape_scene::stepScene(session_->sceneWorld);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    totalStepSeconds_ += seconds;
    ++totalSteps_;
    readout_.stepSeconds += seconds;
    readout_.steps += 1;
    if ((result.flags & drape::kStepNonFinite) != 0) {
      stopOnNonFiniteState();
      return;
    }
    session_->history.recordEvents(world);
  }

  void stopOnNonFiniteState() {
    const drape::World& world = session_->sceneWorld.world;
    char text[160];
    std::snprintf(text, sizeof text, "step %lld (t = %.3f s): the simulation state became non-finite (NaN or infinity)",
                  static_cast<long long>(world.stepCount()), world.time());
    nonFiniteMessage_ = text;
    message_ = nonFiniteMessage_ + "; paused, press R to reset";
    nonFinite_ = true;
    controls_.paused = true;
    grab_.reset();  // the particle cannot be released into a NaN world
  }

  /// --autofire: every cannon fires when the world time reaches the next multiple of the period.
  void autofire() {
    if (options_.autofireSeconds <= 0.0) return;
    drape::World& world = session_->world();
    // The slack keeps 0.5 / (1/60) = 30 steps from landing a rounding error short of the shot.
    while (world.time() + 1e-9 >= nextAutofireTime_) {
      for (int c = 0; c < world.cannonCount(); ++c) world.fire(drape::CannonId{static_cast<std::uint32_t>(c)});
      nextAutofireTime_ += options_.autofireSeconds;
    }
  }

  void drawFrame() {
    int width = 0;
    int height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    if (width > 0 && height > 0) {
      drape_render::RenderOptions renderOptions;
      renderOptions.wireframe = controls_.wireframe;
      renderOptions.shadows = controls_.shadows;
      if (grab_) {
        renderOptions.highlightCloth = grab_->cloth();
        renderOptions.highlightParticle = grab_->particle();
      }
      // A const world: drawing cannot change the simulation.
      const drape::World& world = session_->sceneWorld.world;
      if (controls_.msaaSamples > 0 && bindMultisampledTarget(width, height)) {
        renderer_->draw(world, orbit_.camera(), width, height, renderOptions);
        target_->copyTo(0);
      } else {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        renderer_->draw(world, orbit_.camera(), width, height, renderOptions);
      }
    }
    drawInterface();
  }

  /// Makes the multisampled target the window's size (only when the size or the samples changed) and
  /// binds it; false, with anti-aliasing turned off and a message, if the driver refuses.
  bool bindMultisampledTarget(int width, int height) {
    const std::string error = target_->resize(width, height, controls_.msaaSamples);
    if (!error.empty()) {
      message_ = "anti-aliasing: " + error + "; turned off";
      controls_.msaaSamples = 0;
      return false;
    }
    target_->bind();
    return true;
  }

  void drawInterface() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const drape::World& world = session_->sceneWorld.world;
    Readout readout = shownReadout_;
    readout.liveSpheres = world.liveSphereCount();
    readout.simulatedSeconds = world.time();
    readout.steps = world.stepCount();
    readout.behindSeconds = clock_.droppedSeconds();
    readout.sceneLabels = sceneLabels_;
    readout.sceneIndex = sceneIndex_;
    readout.message = &message_;
    const PanelResult result = drawPanel(controls_, readout);
    drawHelpWindow(controls_.showHelp);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    applyPanel(result);
  }

  void refreshReadout() {
    if (readout_.frameSeconds < kReadoutSeconds) return;
    shownReadout_.framesPerSecond = readout_.frames / readout_.frameSeconds;
    // While paused the last figure stays: "0 ms per step" would read as a free simulation.
    if (readout_.steps > 0) shownReadout_.simulationMsPerStep = 1000.0 * readout_.stepSeconds / readout_.steps;
    readout_ = {};
  }

  // ----- sessions -----

  /// Builds the controls, the camera (when newCamera) and the clock for the current session.
  void startSession(bool newCamera) {
    if (renderer_ != nullptr) {
      renderer_->setClothSurfaces(clothSurfaces(session_->scene));
      renderer_->setColliderShapes(colliderShapes(session_->scene));
    }
    drape::World& world = session_->world();
    const drape::WorldDef& def = world.def();
    controls_.solver = def.solver;
    controls_.gravity = def.gravity;
    controls_.wind = def.wind;
    controls_.windVelocity = def.air ? def.air->wind : drape::Vec3{};
    controls_.gusts = def.air ? def.air->gust.amplitude : 0.0f;
    controls_.damping = def.damping;
    controls_.sceneAir = def.air;
    controls_.windOn = true;  // a scene starts as its file says
    controls_.selfCollisionOn = anySelfCollision(world);
    controls_.tearingOn = true;  // a scene's tearing cloths tear until the switch says otherwise
    controls_.cloths.clear();
    for (std::size_t i = 0; i < session_->scene.cloths.size(); ++i) {
      const drape_scene::NamedCloth& cloth = session_->scene.cloths[i];
      ClothControls entry;
      entry.name = cloth.name;
      entry.cloth = session_->sceneWorld.cloths[i];
      for (int kind = 0; kind < drape::kConstraintKindCount; ++kind) {
        entry.params[kind] = cloth.params(static_cast<drape::ConstraintKind>(kind));
        entry.built[kind] = entry.params[kind].enabled;
      }
      controls_.cloths.push_back(std::move(entry));
    }
    controls_.selectedCannon = 0;
    readSelectedCannon();
    if (newCamera) orbit_ = drape_render::OrbitCamera::fromCamera(sceneCamera());
    clock_.restart(double{def.timestep});
    nextAutofireTime_ = 0.0;
    grab_.reset();
    drag_ = DragMode::None;
    nonFinite_ = false;
    message_.clear();
    nonFiniteMessage_.clear();
    shownReadout_.particles = session_->particles;
    shownReadout_.constraints = session_->constraints;
    shownReadout_.cannonNames = session_->cannonNames;
    shownReadout_.fixedStepsPerFrame = options_.stepsPerFrame > 0;
    const std::string title = "drape demo: " + session_->scene.path;
    glfwSetWindowTitle(window_, title.c_str());
  }

  drape_render::Camera sceneCamera() const {
    const std::optional<drape_scene::SceneCamera>& camera = session_->scene.camera;
    if (!camera) return drape_render::frameWorld(session_->sceneWorld.world);
    return {camera->position, camera->target, camera->fov};
  }

  /// R: the same scene file, read again (it may have been edited), with the camera kept.
  void resetScene() { loadScene(session_->scene.path, /*newCamera=*/false); }

  void switchScene(int index) {
    if (scenes_.empty()) {
      message_ = "no scenes in " + options_.scenesDirectory;
      return;
    }
    const int count = static_cast<int>(scenes_.size());
    loadScene(scenes_[((index % count) + count) % count], /*newCamera=*/true);
  }

  void loadScene(const std::string& path, bool newCamera) {
    releaseGrab();
    drape_scene::SceneResult loaded = drape_scene::loadSceneFile(path);
    if (!loaded.ok()) {
      message_ = loaded.error;  // keep the current scene
      return;
    }
    session_ = std::make_unique<Session>(std::move(*loaded.scene));
    sceneIndex_ = findScene(scenes_, session_->scene.path);
    startSession(newCamera);
  }

  // ----- cannons -----

  drape::CannonId selectedCannon() const {
    return drape::CannonId{static_cast<std::uint32_t>(controls_.selectedCannon)};
  }
  bool hasCannon() const { return session_->sceneWorld.world.cannonCount() > 0; }

  void readSelectedCannon() {
    if (!hasCannon()) return;
    const drape::CannonDef& cannon = session_->sceneWorld.world.cannon(selectedCannon());
    controls_.launch = cannon.launch;
    controls_.aim = aimAnglesOf(cannon.direction);
  }

  void fireSelectedCannon() {
    if (!hasCannon()) {
      message_ = "this scene has no cannon";
      return;
    }
    if (!session_->world().fire(selectedCannon()).isValid()) message_ = "shot refused: max_spheres spheres are live";
  }

  void aimSelectedCannon() {
    if (hasCannon())
      session_->world().aimCannon(selectedCannon(), drape::aimDirection(controls_.aim.yaw, controls_.aim.pitch));
  }

  void applyLaunchParams() {
    if (hasCannon()) session_->world().setLaunchParams(selectedCannon(), controls_.launch);
  }

  // ----- panel -----

  void applyPanel(const PanelResult& result) {
    drape::World& world = session_->world();
    if (result.changes & kChangedSolver) world.setSolverSettings(controls_.solver);
    if (result.changes & kChangedForces) {
      world.setGravity(controls_.gravity);
      applyWind(world, controls_);  // the wind switch decides whether they act
      world.setDamping(controls_.damping);
    }
    if (result.changes & kChangedSwitches) applySwitches();
    if (result.changes & kChangedConstraints) applyConstraintParams();
    if (result.changes & kChangedCannon) readSelectedCannon();
    if (result.changes & kChangedAim) aimSelectedCannon();
    if (result.changes & kChangedLaunch) applyLaunchParams();
    if (result.changes & kChangedPause) clock_.discardBacklog();
    if (result.changes & kRequestFire) fireSelectedCannon();
    if (result.changes & kRequestStep) singleStepRequested_ = true;
    if (result.changes & kRequestReset) resetScene();
    if (result.changes & kRequestScene) switchScene(result.scene);
  }

  void applySwitches() {
    for (const SimulationSwitch& each : simulationSwitches()) each.apply(session_->world(), controls_);
  }

  /// A switch's key flips its flag and applies it.
  void flipSwitch(int key) {
    const SimulationSwitch* flipped = findSwitch(key);
    if (flipped == nullptr) return;
    controls_.*flipped->on = !(controls_.*flipped->on);
    flipped->apply(session_->world(), controls_);
  }

  void applyConstraintParams() {
    for (const ClothControls& cloth : controls_.cloths) {
      for (int kind = 0; kind < drape::kConstraintKindCount; ++kind) {
        if (cloth.built[kind])
          session_->world().setConstraintParams(cloth.cloth, static_cast<drape::ConstraintKind>(kind),
                                                cloth.params[kind]);
      }
    }
  }

  // ----- keys -----

  void installCallbacks() {
    // Set before ImGui's backend is initialised, which then chains to them.
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
      if (action != GLFW_RELEASE) appOf(window).onKey(key, action == GLFW_REPEAT, mods);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* window, int button, int action, int mods) {
      appOf(window).onMouseButton(button, action == GLFW_PRESS, mods);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* window, double /*x*/, double y) { appOf(window).onScroll(y); });
  }

  static DemoApp& appOf(GLFWwindow* window) { return *static_cast<DemoApp*>(glfwGetWindowUserPointer(window)); }

  /// Key presses (and auto-repeats, for the keys that step a value).
  void onKey(int key, bool repeat, int /*mods*/) {
    if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureKeyboard) return;
    const KeyBinding* binding = findKeyBinding(key);
    if (binding == nullptr || binding->held) return;  // held keys are polled every frame
    const bool repeats = binding->action == Action::SpeedUp || binding->action == Action::SpeedDown ||
                         binding->action == Action::BiggerShot || binding->action == Action::SmallerShot ||
                         binding->action == Action::SingleStep;
    if (repeat && !repeats) return;
    perform(binding->action, key);
  }

  void perform(Action action, int key) {
    switch (action) {
      case Action::Fire:
        fireSelectedCannon();
        break;
      case Action::NextCannon:
        selectNextCannon();
        break;
      case Action::SpeedUp:
        changeSpeed(kSpeedPerPress);
        break;
      case Action::SpeedDown:
        changeSpeed(-kSpeedPerPress);
        break;
      case Action::BiggerShot:
        scaleShot(kRadiusPerPress);
        break;
      case Action::SmallerShot:
        scaleShot(1.0f / kRadiusPerPress);
        break;
      case Action::Pause:
        togglePause();
        break;
      case Action::SingleStep:
        singleStepRequested_ = controls_.paused;
        break;
      case Action::Reset:
        resetScene();
        break;
      case Action::NextScene:
        switchScene(sceneIndex_ + 1);
        break;
      case Action::PreviousScene:
        switchScene(sceneIndex_ < 0 ? -1 : sceneIndex_ - 1);
        break;
      case Action::SceneByNumber:
        switchSceneByNumber(sceneNumberOfKey(key));
        break;
      case Action::Wireframe:
        controls_.wireframe = !controls_.wireframe;
        break;
      case Action::Shadows:
        controls_.shadows = !controls_.shadows;
        break;
      case Action::Antialiasing:
        controls_.msaaSamples = controls_.msaaSamples > 0 ? 0 : 4;
        break;
      case Action::Help:
        controls_.showHelp = !controls_.showHelp;
        break;
      case Action::Switch:
        flipSwitch(key);
        break;
      case Action::Quit:
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
        break;
      case Action::AimLeft:
      case Action::AimRight:
      case Action::AimUp:
      case Action::AimDown:
        break;  // held: applyHeldKeys
    }
  }

  void togglePause() {
    controls_.paused = !controls_.paused;
    clock_.discardBacklog();
  }

  void selectNextCannon() {
    const int count = session_->sceneWorld.world.cannonCount();
    if (count == 0) return;
    controls_.selectedCannon = (controls_.selectedCannon + 1) % count;
    readSelectedCannon();
  }

  void changeSpeed(float delta) {
    controls_.launch.speed = std::max(0.0f, controls_.launch.speed + delta);
    applyLaunchParams();
  }

  void scaleShot(float radiusFactor) {
    controls_.launch.radius *= radiusFactor;
    controls_.launch.mass *= radiusFactor * radiusFactor * radiusFactor;
    applyLaunchParams();
  }

  void switchSceneByNumber(int number) {
    if (number >= 0 && number < static_cast<int>(scenes_.size())) switchScene(number);
  }

  /// Arrow keys turn the selected cannon at a fixed rate while held, whatever the frame rate.
  void applyHeldKeys(double frameSeconds) {
    if (!hasCannon() || ImGui::GetIO().WantCaptureKeyboard) return;
    const auto down = [this](int key) { return glfwGetKey(window_, key) == GLFW_PRESS ? 1 : 0; };
    const int yawSign = down(GLFW_KEY_LEFT) - down(GLFW_KEY_RIGHT);
    const int pitchSign = down(GLFW_KEY_UP) - down(GLFW_KEY_DOWN);
    if (yawSign == 0 && pitchSign == 0) return;
    controls_.aim = turnAim(controls_.aim, yawSign, pitchSign, frameSeconds);
    aimSelectedCannon();
  }

  // ----- mouse -----

  void onMouseButton(int button, bool pressed, int mods) {
    if (!pressed) {
      if (drag_ == DragMode::Grab) releaseGrab();
      drag_ = DragMode::None;
      return;
    }
    if (drag_ != DragMode::None || button > GLFW_MOUSE_BUTTON_MIDDLE) return;
    if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse) return;
    glfwGetCursorPos(window_, &cursorX_, &cursorY_);
    const auto which = static_cast<MouseButton>(button);
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    const bool mayGrab = which == MouseButton::Left && !shift && !nonFinite_;
    drag_ = dragModeForPress(which, shift, mayGrab && tryGrab());
  }

  void onScroll(double scrollY) {
    if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse) return;
    orbit_.zoom(zoomFactorForScroll(scrollY));
  }

  drape_render::Ray rayUnderCursor() const {
    int width = 0;
    int height = 0;
    glfwGetWindowSize(window_, &width, &height);
    const Ndc ndc = cursorToNdc(cursorX_, cursorY_, width, height);
    const float aspect = static_cast<float>(std::max(1, width)) / static_cast<float>(std::max(1, height));
    return drape_render::cameraRay(orbit_.camera(), aspect, ndc.x, ndc.y);
  }

  /// Grabs the particle under the cursor, if any.
  bool tryGrab() {
    const float reach = std::max(kMinPickMetres, kPickFractionOfDistance * orbit_.distance);
    const drape_render::Ray ray = rayUnderCursor();
    const std::optional<drape_render::ParticlePick> pick =
        drape_render::pickParticle(session_->sceneWorld.world, ray, reach);
    if (!pick) return false;
    grab_.emplace(session_->world(), pick->cloth, pick->particle, -ray.direction);
    ++grabs_;
    return true;
  }

  /// Follows the cursor with the camera or the grabbed particle.
  void updateDrag() {
    if (drag_ == DragMode::None) return;
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(window_, &x, &y);
    const double dx = x - cursorX_;
    const double dy = y - cursorY_;
    cursorX_ = x;
    cursorY_ = y;
    if (drag_ == DragMode::Orbit) {
      const OrbitDelta turn = orbitDeltaForDrag(dx, dy);
      orbit_.rotate(turn.yaw, turn.pitch);
    } else if (drag_ == DragMode::Pan) {
      int width = 0;
      int height = 0;
      glfwGetWindowSize(window_, &width, &height);
      const PanDelta pan = panDeltaForDrag(dx, dy, height, orbit_.fovDegrees);
      orbit_.pan(pan.right, pan.up);
    } else if (drag_ == DragMode::Grab && grab_) {
      grab_->follow(rayUnderCursor());
      // The frame moves only in steps: a paused world is shown the particle moving at once.
      if (controls_.paused) grab_->showWhilePaused(session_->world());
    }
  }

  /// Lets the grabbed particle go, with the velocity the drag gave it.
  void releaseGrab() {
    if (grab_ && !nonFinite_) grab_->release(session_->world());
    grab_.reset();
    if (drag_ == DragMode::Grab) drag_ = DragMode::None;
  }

  // ----- state -----

  const DemoOptions& options_;
  StepClock clock_;
  std::vector<std::string> scenes_;
  std::vector<std::string> sceneLabels_;
  int sceneIndex_ = -1;
  std::unique_ptr<Session> session_;
  GLFWwindow* window_ = nullptr;
  drape_render::Renderer* renderer_ = nullptr;
  drape_render::RenderTarget* target_ = nullptr;  // the scene is drawn here, then copied to the window
  drape_render::OrbitCamera orbit_;
  Controls controls_;
  Readout shownReadout_;
  ReadoutWindow readout_;
  std::string message_;           // shown in the panel
  std::string nonFiniteMessage_;  // the error of a non-finite state, for the exit
  bool nonFinite_ = false;
  bool singleStepRequested_ = false;
  double nextAutofireTime_ = 0.0;
  DragMode drag_ = DragMode::None;
  std::optional<ParticleDrag> grab_;
  std::int64_t grabs_ = 0;  // particles grabbed in the run (DemoReport::grabs)
  double cursorX_ = 0.0;
  double cursorY_ = 0.0;
  std::int64_t frames_ = 0;
  double runSeconds_ = 0.0;
  std::int64_t totalSteps_ = 0;
  double totalStepSeconds_ = 0.0;
};

}  // namespace

DemoOutcome runDemo(const DemoOptions& options, drape_scene::Scene scene) {
  DemoApp app(options, std::move(scene));
  return app.run();
}

}  // namespace drape_demo
