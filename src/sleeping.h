#pragma once
// Sleeping (WorldDef::sleep, docs/physics.md "Sleeping"): bodies that have come to rest stop being
// simulated until something reaches them or moves them.
//
// Bodies are the cloths and the live spheres. Two bodies *touch* when their boxes overlap: a cloth's
// bounds, a sphere's contact box (sphereContactBox, the broad phase's). Touching bodies make a group,
// and a group falls asleep together, at the end of a step, once every body in it has been still for
// SleepDef::seconds (a cloth: every particle slower than SleepDef::speed; a sphere: slower than
// WorldDef::restSpeed), and none is disturbed (a moving collider within reach, a moving attachment,
// gusting air: the world decides, sleepDisturbed). A sleeping body has zero velocity (x_prev = x, no
// carry), so waking releases no stored motion. It is not integrated, bounded, swept or gathered: a
// sleeping sphere has inverse mass 0, as a free slot, and a sleeping cloth is skipped by every stage.
//
// Because a group sleeps whole and anything awake that reaches a sleeping body wakes it (and what it
// touches, in turn) before contacts are gathered, no awake body ever has a contact with a sleeping
// one, so leaving the sleepers out of the step changes nothing for the bodies that are simulated.
// Every decision is made on the calling thread, in index order, from the state only: the bytes do not
// depend on the thread count.

#include <cstdint>
#include <span>

#include "aligned_array.h"
#include "cloth.h"
#include "colliders/collider.h"
#include "colliders/collider_contacts.h"
#include "sphere_grid.h"
#include "sphere_pool.h"
#include "thread_pool.h"

namespace drape {

// Scratch and counts of sleeping, sized when the world is made and when a cloth is added: a step
// allocates nothing. A node is a body: cloth c is node c, sphere slot k node clothCapacity + k.
struct SleepState {
  std::uint32_t sleeping = 0;                   // sleeping cloths and spheres
  std::uint32_t clothCapacity = 0;              // cloth nodes sized for
  AlignedArray<std::uint32_t> group;            // union-find parent of each node
  AlignedArray<std::uint32_t> groupStillSteps;  // per group root: the fewest still steps of its bodies
  AlignedArray<std::uint8_t> disturbed;         // per node, set by the world before updateSleep
  AlignedArray<std::uint32_t> queue;            // bodies woken and not yet looked around, as nodes
  AlignedArray<std::uint32_t> members;          // sphere slots in the grid (sleeping ones, or awake ones)
  AlignedArray<Aabb> boxes;                     // contact box of each sphere slot
  SphereGrid grid;
};

// Sizes the scratch for `cloths` cloths and `sphereCapacity` sphere slots.
void reserveSleepState(SleepState& state, std::size_t cloths, int sphereCapacity);

// A body falls asleep with zero velocity, or wakes with zero velocity (it had none while asleep).
void sleepCloth(Cloth& cloth, SleepState& state);
void wakeCloth(Cloth& cloth, SleepState& state);
void sleepSphere(SpherePool& spheres, std::uint32_t k, SleepState& state);
void wakeSphere(SpherePool& spheres, std::uint32_t k, SleepState& state);
// Wakes every sleeping body.
void wakeEverything(std::span<Cloth> cloths, SpherePool& spheres, SleepState& state);
// Wakes the sleeping bodies whose bounds or contact boxes overlap box (what rested on a sphere that
// is culled). Their neighbours wake in the next wakeReachedBodies.
void wakeBodiesNear(const Aabb& box, std::span<Cloth> cloths, SpherePool& spheres, SleepState& state);

// What the world does to a body that wakeReachedBodies wakes: integrates it over the substep, as the
// substep's integration would have had it been awake (a cloth: also its attachments, bounds and
// multipliers), so that it goes on with exactly the bytes of a body that was awake and at rest.
struct WokenBodies {
  void (*integrate)(void* context, bool isCloth, std::uint32_t index) = nullptr;
  void* context = nullptr;
};

// Wakes every sleeping body that an awake one reaches now (the boxes overlap), then what those reach,
// until nothing more wakes. Per substep, after integration (the awake bodies' boxes are where this
// substep's contacts will look), before gathering contacts.
void wakeReachedBodies(std::span<Cloth> cloths, SpherePool& spheres, SleepState& state, WokenBodies woken);

// Whether a collider that moves (non-zero velocity) may come within `reach` of box, the colliders
// placed over the coming step.
bool nearMovingCollider(std::span<const Collider> colliders, std::span<const ColliderSubstep> placed, const Aabb& box,
                        float reach);

// The reach within which a moving collider disturbs a cloth (its thickness and a link: what the
// cloth's contacts with it look within, and more).
inline float disturbanceReach(const Cloth& cloth) { return cloth.thickness + cloth.spacing; }

// Settings of updateSleep.
struct SleepSettings {
  float clothSpeed = 0.0f;   // m/s, SleepDef::speed
  float sphereSpeed = 0.0f;  // m/s, WorldDef::restSpeed
  std::uint32_t steps = 1;   // still steps before a group sleeps (SleepDef::seconds in steps, >= 1)
  float substepSeconds = 0.0f;
};

// The end of a step: counts the still steps of every awake body and puts to sleep each group of
// touching bodies whose every body has been still for settings.steps. state.disturbed must be set
// for every node (1: kept awake).
void updateSleep(std::span<Cloth> cloths, SpherePool& spheres, const SleepSettings& settings, SleepState& state,
                 ThreadPool& pool);

}  // namespace drape
