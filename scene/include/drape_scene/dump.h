#pragma once
/// \file dump.h
/// The state dump that `drape run --dump FILE` writes: cloth particle positions and every sphere that
/// existed during the run, as JSON (format in docs/scene-format.md). The same scene run for the same
/// number of steps gives byte-identical text.

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "drape/ids.h"
#include "drape/world.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace drape_scene {

/// Every sphere that appeared during a run, in order of appearance, with its name: placed spheres
/// by their scene name, cannon shots as "<cannon name>#<k>" with k counted from 0 per cannon.
/// A culled sphere keeps the state it had when it was culled.
class SphereHistory {
 public:
  /// One sphere of the run.
  struct Entry {
    std::string name;          ///< scene name or "<cannon name>#<k>"
    drape::SphereId id;        ///< its handle (stale once culled)
    drape::SphereState state;  ///< filled when culled (active false); read from the world otherwise
  };

  /// Starts with the scene's placed spheres, by the ids buildWorld returned.
  SphereHistory(const Scene& scene, const SceneWorld& sceneWorld);

  /// Reads the events of the last step (call after every step): names new shots and keeps the
  /// state of culled spheres.
  void recordEvents(const drape::World& world);

  /// The spheres in order of appearance.
  std::span<const Entry> entries() const { return entries_; }

 private:
  void addEntry(std::string name, drape::SphereId id, const drape::SphereState& state);
  void recordSpawn(const drape::World& world, const drape::SphereEvent& event);
  void recordCull(const drape::SphereEvent& event);
  std::string nameOfShot(drape::CannonId cannon);

  std::vector<std::string> cannonNames_;  // by cannon index
  std::vector<int> shotsPerCannon_;       // shots named so far, by cannon index
  int unnamedSpheres_ = 0;                // spheres placed by code outside the scene
  std::vector<Entry> entries_;
  std::unordered_map<std::uint32_t, std::size_t> liveBySlot_;  // slot index -> entry of its live sphere
};

/// The dump document of the world's current state as JSON text (one line, then a newline):
/// {"time", "steps", "cloths": [{"name", "positions"}], "spheres": [{"name", "active", "position",
/// "velocity", "radius", "mass"}]}, then, when the scene has colliders, "colliders": [{"name",
/// "position", "rotation", "velocity", "angular_velocity"}]. Floats are written in their shortest
/// round-trip decimal form.
std::string dumpText(const Scene& scene, const SceneWorld& sceneWorld, const SphereHistory& history);

}  // namespace drape_scene
