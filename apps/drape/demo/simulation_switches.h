#pragma once
/// \file simulation_switches.h
/// The simulation's live on/off switches (wind, self-collision and tearing, rows of
/// simulationSwitches()): each is a flag in Controls, a checkbox in the panel, a key with a help
/// line (Action::Switch in the key table) and a function that makes the world follow the flag.
/// Nothing here needs a window, so it is unit-tested.

#include <optional>
#include <span>

#include "demo_panel.h"
#include "drape/world.h"
#include "drape/world_def.h"

namespace drape_demo {

/// One live on/off switch.
struct SimulationSwitch {
  const char* label = "";                                   ///< the panel's checkbox ("wind")
  int key = 0;                                              ///< GLFW key that flips it (bound to Action::Switch)
  bool Controls::*on = nullptr;                             ///< the flag it flips
  void (*apply)(drape::World&, const Controls&) = nullptr;  ///< makes the world follow the flags
};

/// Every switch, in the order the panel shows them.
std::span<const SimulationSwitch> simulationSwitches();

/// The switch a key flips; none for other keys.
const SimulationSwitch* findSwitch(int key);

/// The air the world gets from the panel: none while the wind switch is off; otherwise the scene's
/// air with the panel's wind and gusts, or, in a scene without air, the library's default air once
/// the panel asks for some wind (a scene without air stays without it, and as fast, until then).
std::optional<drape::AirDef> airOf(const Controls& controls);

/// The wind pressure the world gets from the panel: none while the wind switch is off.
drape::Vec3 windPressureOf(const Controls& controls);

/// Gives the world the panel's air and wind pressure (airOf, windPressureOf).
void applyWind(drape::World& world, const Controls& controls);

/// Whether a scene starts with the self-collision switch on: when any of its cloths collides with
/// itself (ClothDef::selfCollision, the scene's "self_collision").
bool anySelfCollision(const drape::World& world);

/// Turns self-collision and cloth-cloth collision on or off for every cloth of the world, as the
/// switch says (World::setSelfCollision); a cloth it changes is woken, so that the change shows at once.
void applySelfCollision(drape::World& world, const Controls& controls);

/// Lets every cloth that can tear tear, or holds their links, as the switch says (World::setTearing).
void applyTearing(drape::World& world, const Controls& controls);

}  // namespace drape_demo
