#include "demo_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <numbers>

#include "simulation_switches.h"

namespace drape_demo {
namespace {

/// Names of the constraint families, by ConstraintKind.
constexpr const char* kConstraintKindNames[drape::kConstraintKindCount] = {"structural", "shear", "bend"};

constexpr float kMaxCompliance = 1e-2f;  // m/N; beyond it a 30 x 30 cloth behaves like a rubber sheet
constexpr float kMinTolerance = 1e-6f;
constexpr float kPanelWidth = 400.0f;  // pixels
constexpr float kMaxTolerance = 1e-1f;

/// Sets bit in changes when changed is true.
void note(PanelResult& result, bool changed, std::uint32_t bit) {
  if (changed) result.changes |= bit;
}

void drawStatistics(const Readout& readout) {
  ImGui::Text("%.1f fps   %.3f ms per step", readout.framesPerSecond, readout.simulationMsPerStep);
  ImGui::Text("t = %.2f s   step %lld", readout.simulatedSeconds, static_cast<long long>(readout.steps));
  ImGui::Text("particles %d   constraints %d   live spheres %d", readout.particles, readout.constraints,
              readout.liveSpheres);
  if (readout.fixedStepsPerFrame) {
    ImGui::TextDisabled("fixed steps per frame (--steps-per-frame)");
  } else if (readout.behindSeconds > 0.0) {
    ImGui::TextDisabled("%.2f s behind real time (slow frames)", readout.behindSeconds);
  }
  if (readout.message != nullptr && !readout.message->empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1.0f));
    ImGui::TextWrapped("%s", readout.message->c_str());
    ImGui::PopStyleColor();
  }
}

void drawSceneMenu(const Readout& readout, PanelResult& result) {
  const bool listed = readout.sceneIndex >= 0 && readout.sceneIndex < int(readout.sceneLabels.size());
  const char* preview = listed ? readout.sceneLabels[readout.sceneIndex].c_str() : "(not in the scenes directory)";
  if (ImGui::BeginCombo("scene", preview)) {
    for (int i = 0; i < int(readout.sceneLabels.size()); ++i) {
      if (ImGui::Selectable(readout.sceneLabels[i].c_str(), i == readout.sceneIndex)) {
        result.changes |= kRequestScene;
        result.scene = i;
      }
    }
    ImGui::EndCombo();
  }
}

void drawAntialiasingChoice(Controls& controls) {
  constexpr const char* kLabels[] = {"off", "2x MSAA", "4x MSAA", "8x MSAA"};
  constexpr int kSamples[] = {0, 2, 4, 8};
  int choice = 0;
  for (int i = 0; i < 4; ++i) choice = controls.msaaSamples >= kSamples[i] ? i : choice;
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::Combo("anti-aliasing", &choice, kLabels, 4)) controls.msaaSamples = kSamples[choice];
}

void drawRunButtons(Controls& controls, PanelResult& result) {
  note(result, ImGui::Checkbox("paused", &controls.paused), kChangedPause);
  ImGui::SameLine();
  ImGui::BeginDisabled(!controls.paused);
  note(result, ImGui::Button("step"), kRequestStep);
  ImGui::EndDisabled();
  ImGui::SameLine();
  note(result, ImGui::Button("reset"), kRequestReset);
  ImGui::Checkbox("wireframe", &controls.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("shadows", &controls.shadows);
  ImGui::SameLine();
  ImGui::Checkbox("help", &controls.showHelp);
  drawAntialiasingChoice(controls);
}

/// A checkbox for each switch of the simulation, on one line: wind and self-collision (tearing joins
/// them as a row of simulationSwitches()).
void drawSwitches(Controls& controls, PanelResult& result) {
  bool first = true;
  for (const SimulationSwitch& each : simulationSwitches()) {
    if (!first) ImGui::SameLine();
    first = false;
    note(result, ImGui::Checkbox(each.label, &(controls.*each.on)), kChangedSwitches);
  }
}

void drawSolverControls(Controls& controls, PanelResult& result) {
  if (!ImGui::CollapsingHeader("solver", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool changed = ImGui::SliderInt("iterations", &controls.solver.iterations, 1, 50);
  changed |= ImGui::SliderInt("substeps", &controls.solver.substeps, 1, 16);
  changed |= ImGui::SliderFloat("tolerance", &controls.solver.tolerance, kMinTolerance, kMaxTolerance, "%.1e",
                                ImGuiSliderFlags_Logarithmic);
  // Typed values can leave the slider's range; the world asserts iterations and substeps >= 1.
  controls.solver.iterations = std::max(1, controls.solver.iterations);
  controls.solver.substeps = std::max(1, controls.solver.substeps);
  controls.solver.tolerance = std::max(0.0f, controls.solver.tolerance);
  note(result, changed, kChangedSolver);
}

void drawForceControls(Controls& controls, PanelResult& result) {
  if (!ImGui::CollapsingHeader("forces", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool changed = ImGui::DragFloat3("gravity m/s^2", &controls.gravity.x, 0.05f, -50.0f, 50.0f, "%.2f");
  changed |= ImGui::DragFloat3("wind m/s", &controls.windVelocity.x, 0.05f, -40.0f, 40.0f, "%.2f");
  changed |= ImGui::SliderFloat("gusts", &controls.gusts, 0.0f, 1.0f, "%.2f");
  changed |= ImGui::DragFloat3("pressure N/m^2", &controls.wind.x, 0.02f, -20.0f, 20.0f, "%.2f");
  controls.gusts = std::clamp(controls.gusts, 0.0f, drape::kMaxGustAmplitude);
  changed |= ImGui::SliderFloat("damping 1/s", &controls.damping, 0.0f, 5.0f, "%.3f");
  controls.damping = std::max(0.0f, controls.damping);
  note(result, changed, kChangedForces);
}

void drawClothControls(Controls& controls, PanelResult& result) {
  if (!ImGui::CollapsingHeader("cloth constraints")) return;
  for (std::size_t c = 0; c < controls.cloths.size(); ++c) {
    ClothControls& cloth = controls.cloths[c];
    ImGui::PushID(static_cast<int>(c));
    if (ImGui::TreeNode("cloth", "%s", cloth.name.c_str())) {
      for (int kind = 0; kind < drape::kConstraintKindCount; ++kind) {
        ImGui::PushID(kind);
        ImGui::TextUnformatted(kConstraintKindNames[kind]);
        if (!cloth.built[kind]) {
          ImGui::SameLine();
          ImGui::TextDisabled("(not built in this scene)");
        } else {
          drape::ConstraintParams& params = cloth.params[kind];
          bool changed = ImGui::SliderFloat("stiffness", &params.stiffness, 0.01f, 1.0f, "%.2f");
          changed |= ImGui::SliderFloat("compliance m/N", &params.compliance, 0.0f, kMaxCompliance, "%.2e",
                                        ImGuiSliderFlags_Logarithmic);
          params.stiffness = std::clamp(params.stiffness, 0.01f, 1.0f);
          params.compliance = std::max(0.0f, params.compliance);
          note(result, changed, kChangedConstraints);
        }
        ImGui::PopID();
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

void drawCannonControls(Controls& controls, const Readout& readout, PanelResult& result) {
  if (!ImGui::CollapsingHeader("cannon", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const int cannonCount = static_cast<int>(readout.cannonNames.size());
  if (cannonCount == 0) {
    ImGui::TextDisabled("this scene has no cannon (Space does nothing)");
    return;
  }
  controls.selectedCannon = std::clamp(controls.selectedCannon, 0, cannonCount - 1);
  if (ImGui::BeginCombo("selected (Tab)", readout.cannonNames[controls.selectedCannon].c_str())) {
    for (int i = 0; i < cannonCount; ++i) {
      if (ImGui::Selectable(readout.cannonNames[i].c_str(), i == controls.selectedCannon)) {
        controls.selectedCannon = i;
        result.changes |= kChangedCannon;
      }
    }
    ImGui::EndCombo();
  }
  bool aimed = ImGui::SliderAngle("yaw", &controls.aim.yaw, -180.0f, 180.0f);
  const float maxPitchDegrees = kMaxAimPitch * 180.0f / std::numbers::pi_v<float>;
  aimed |= ImGui::SliderAngle("pitch", &controls.aim.pitch, -maxPitchDegrees, maxPitchDegrees);
  note(result, aimed, kChangedAim);
  bool launch = ImGui::SliderFloat("speed m/s", &controls.launch.speed, 0.0f, 300.0f, "%.1f");
  launch |= ImGui::SliderFloat("radius m", &controls.launch.radius, 0.02f, 1.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
  launch |= ImGui::SliderFloat("mass kg", &controls.launch.mass, 0.01f, 50.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
  // The world asserts speed >= 0 and radius, mass > 0; typed values may be anything.
  controls.launch.speed = std::max(0.0f, controls.launch.speed);
  controls.launch.radius = std::max(0.001f, controls.launch.radius);
  controls.launch.mass = std::max(0.001f, controls.launch.mass);
  note(result, launch, kChangedLaunch);
  note(result, ImGui::Button("fire (Space)"), kRequestFire);
}

}  // namespace

PanelResult drawPanel(Controls& controls, const Readout& readout) {
  PanelResult result;
  ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
  // A fixed width and the height of what is open: long messages wrap instead of widening the panel.
  ImGui::SetNextWindowSizeConstraints(ImVec2(kPanelWidth, 0.0f), ImVec2(kPanelWidth, FLT_MAX));
  if (ImGui::Begin("drape", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    drawStatistics(readout);
    ImGui::Separator();
    drawSceneMenu(readout, result);
    drawRunButtons(controls, result);
    drawSwitches(controls, result);
    drawSolverControls(controls, result);
    drawForceControls(controls, result);
    drawClothControls(controls, result);
    drawCannonControls(controls, readout, result);
  }
  ImGui::End();
  return result;
}

void drawHelpWindow(bool& open) {
  if (!open) return;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  // Bottom right: the scenes frame their cloth in the upper middle, and the panel is top left.
  ImGui::SetNextWindowPos(
      ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - 10.0f, viewport->WorkPos.y + viewport->WorkSize.y - 10.0f),
      ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
  if (ImGui::Begin("help (H)", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::BeginTable("keys", 2)) {
      for (const KeyBinding& binding : keyBindings()) {
        if (binding.keyName[0] == '\0') continue;  // a second key of the row above
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(binding.keyName);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(binding.description);
      }
      for (const MouseBinding& binding : mouseBindings()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(binding.gesture);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(binding.description);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace drape_demo
