#include "simulation_switches.h"

// Only the key codes are needed; no GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace drape_demo {
namespace {

// One row a switch. Tearing goes here too, with its Controls flag and the World setter that follows it.
constexpr SimulationSwitch kSwitches[] = {
    {"wind", GLFW_KEY_A, &Controls::windOn, &applyWind},
    {"self-collision", GLFW_KEY_C, &Controls::selfCollisionOn, &applySelfCollision},
    {"tearing", GLFW_KEY_T, &Controls::tearingOn, &applyTearing},
};

}  // namespace

std::span<const SimulationSwitch> simulationSwitches() { return kSwitches; }

const SimulationSwitch* findSwitch(int key) {
  for (const SimulationSwitch& each : kSwitches)
    if (each.key == key) return &each;
  return nullptr;
}

std::optional<drape::AirDef> airOf(const Controls& controls) {
  if (!controls.windOn) return std::nullopt;
  const bool wanted = controls.windVelocity != drape::Vec3{} || controls.gusts > 0.0f;
  if (!controls.sceneAir && !wanted) return std::nullopt;
  drape::AirDef air = controls.sceneAir.value_or(drape::AirDef{});
  air.wind = controls.windVelocity;
  air.gust.amplitude = controls.gusts;
  return air;
}

drape::Vec3 windPressureOf(const Controls& controls) { return controls.windOn ? controls.wind : drape::Vec3{}; }

void applyWind(drape::World& world, const Controls& controls) {
  world.setWind(windPressureOf(controls));
  const std::optional<drape::AirDef> air = airOf(controls);
  // No setAir(nullopt) on a world without air: it would wake sleeping cloths for nothing.
  if (air || world.def().air) world.setAir(air);
}

bool anySelfCollision(const drape::World& world) {
  for (int i = 0; i < world.clothCount(); ++i)
    if (world.selfCollision(world.clothId(i))) return true;
  return false;
}

void applySelfCollision(drape::World& world, const Controls& controls) {
  for (int i = 0; i < world.clothCount(); ++i) {
    const drape::ClothId cloth = world.clothId(i);
    // Every switch is applied when any of them changes: a cloth already as asked is left asleep.
    if (world.selfCollision(cloth) == controls.selfCollisionOn) continue;
    world.setSelfCollision(cloth, controls.selfCollisionOn);
    // A pile asleep in its folds would otherwise only feel the change once something touched it.
    world.wake(cloth);
  }
}

void applyTearing(drape::World& world, const Controls& controls) {
  for (int i = 0; i < world.clothCount(); ++i) world.setTearing(world.clothId(i), controls.tearingOn);
}

}  // namespace drape_demo
