#include "drape_scene/dump.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace drape_scene {
namespace {

// ordered_json keeps the documented key order.
using Json = nlohmann::ordered_json;

/// A float as the double with the same shortest decimal form ("0.1", not "0.10000000149011612"):
/// the JSON stays short and still reads back to exactly the same float.
Json number(float value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text - 1, value);
  if (error != std::errc()) return Json(double{value});
  *end = '\0';
  return Json(std::strtod(text, nullptr));
}

Json vector(drape::Vec3 v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }

// Positions in the order of the cloth's definition: a grid's particles, a mesh file's vertices (a
// vertex the library left out, in no triangle, where it was defined).
Json clothJson(const NamedCloth& named, const drape::ClothView& view) {
  Json positions = Json::array();
  for (std::size_t v = 0; v < view.vertexParticle.size(); ++v) {
    const std::uint32_t k = view.vertexParticle[v];
    const drape::Vec3 p =
        k != drape::kNoParticle ? drape::Vec3{view.x[k], view.y[k], view.z[k]} : named.mesh->def.positions[v];
    positions.push_back(Json::array({number(p.x), number(p.y), number(p.z)}));
  }
  Json cloth = Json::object();
  cloth["name"] = named.name;
  cloth["positions"] = std::move(positions);
  return cloth;
}

// The wind's velocity where a cloth is now (the mean of its particles), m/s: what the air blows at it,
// gusts included.
Json clothWind(const drape::AirDef& air, const drape::ClothView& view, double seconds) {
  double x = 0.0, y = 0.0, z = 0.0;
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    x += view.x[k];
    y += view.y[k];
    z += view.z[k];
  }
  const double count = static_cast<double>(std::max<std::size_t>(view.x.size(), 1));
  const drape::Vec3 centre{static_cast<float>(x / count), static_cast<float>(y / count), static_cast<float>(z / count)};
  return vector(drape::windVelocityAt(air, centre, seconds));
}

Json sphereJson(const std::string& name, const drape::SphereState& state) {
  Json sphere = Json::object();
  sphere["name"] = name;
  sphere["active"] = state.active;
  sphere["position"] = vector(state.position);
  sphere["velocity"] = vector(state.velocity);
  sphere["radius"] = number(state.radius);
  sphere["mass"] = number(state.mass);
  return sphere;
}

// Where a collider is and how it moves: the world's state of it, by its scene name.
Json colliderJson(const NamedCollider& named, const drape::ColliderState& state) {
  const drape::Quat q = state.transform.rotation;
  Json collider = Json::object();
  collider["name"] = named.name;
  collider["position"] = vector(state.transform.position);
  collider["rotation"] = Json::array({number(q.x), number(q.y), number(q.z), number(q.w)});
  collider["velocity"] = vector(state.linearVelocity);
  collider["angular_velocity"] = vector(state.angularVelocity);
  return collider;
}

}  // namespace

SphereHistory::SphereHistory(const Scene& scene, const SceneWorld& sceneWorld)
    : shotsPerCannon_(scene.cannons.size(), 0) {
  for (const NamedCannon& cannon : scene.cannons) cannonNames_.push_back(cannon.name);
  for (std::size_t i = 0; i < scene.spheres.size() && i < sceneWorld.spheres.size(); ++i) {
    const drape::SphereDef& def = scene.spheres[i].sphere;
    drape::SphereState state;
    state.position = def.position;
    state.velocity = def.velocity;
    state.radius = def.radius;
    state.mass = def.mass;
    state.active = true;
    addEntry(scene.spheres[i].name, sceneWorld.spheres[i], state);
  }
}

void SphereHistory::recordEvents(const drape::World& world) {
  for (const drape::SphereEvent& event : world.events()) {
    if (event.kind == drape::SphereEvent::Kind::Spawned)
      recordSpawn(world, event);
    else
      recordCull(event);
  }
}

void SphereHistory::addEntry(std::string name, drape::SphereId id, const drape::SphereState& state) {
  liveBySlot_[id.index] = entries_.size();
  entries_.push_back({std::move(name), id, state});
}

std::string SphereHistory::nameOfShot(drape::CannonId cannon) {
  if (cannon.isValid() && cannon.index < cannonNames_.size())
    return cannonNames_[cannon.index] + "#" + std::to_string(shotsPerCannon_[cannon.index]++);
  return "sphere#" + std::to_string(unnamedSpheres_++);
}

void SphereHistory::recordSpawn(const drape::World& world, const drape::SphereEvent& event) {
  // Placed scene spheres are known from buildWorld already; the world may report them as well.
  const auto live = liveBySlot_.find(event.sphere.index);
  if (live != liveBySlot_.end() && entries_[live->second].id == event.sphere) return;
  drape::SphereState state;
  if (world.isActive(event.sphere)) {
    state = world.sphere(event.sphere);
  } else {  // culled in the step that fired it: the Culled event that follows sets the final state
    state.position = event.position;
    state.velocity = event.velocity;
    if (event.cannon.isValid() && static_cast<int>(event.cannon.index) < world.cannonCount()) {
      state.radius = world.cannon(event.cannon).launch.radius;
      state.mass = world.cannon(event.cannon).launch.mass;
    }
    state.cannon = event.cannon;
    state.shot = event.shot;
  }
  state.active = true;
  addEntry(nameOfShot(event.cannon), event.sphere, state);
}

void SphereHistory::recordCull(const drape::SphereEvent& event) {
  const auto live = liveBySlot_.find(event.sphere.index);
  if (live == liveBySlot_.end() || !(entries_[live->second].id == event.sphere)) return;
  drape::SphereState& state = entries_[live->second].state;
  state.position = event.position;
  state.velocity = event.velocity;
  state.active = false;
  liveBySlot_.erase(live);
}

std::string dumpText(const Scene& scene, const SceneWorld& sceneWorld, const SphereHistory& history) {
  const drape::World& world = sceneWorld.world;
  Json document = Json::object();
  document["time"] = world.time();
  document["steps"] = world.stepCount();
  Json cloths = Json::array();
  for (std::size_t i = 0; i < scene.cloths.size() && i < sceneWorld.cloths.size(); ++i) {
    const drape::ClothView view = world.cloth(sceneWorld.cloths[i]);
    Json cloth = clothJson(scene.cloths[i], view);
    // Only with air, so that the dump of a scene without it is what it always was.
    if (world.def().air) cloth["wind"] = clothWind(*world.def().air, view, world.time());
    cloths.push_back(std::move(cloth));
  }
  document["cloths"] = std::move(cloths);
  Json spheres = Json::array();
  for (const SphereHistory::Entry& entry : history.entries()) {
    if (entry.state.active && world.isActive(entry.id)) {
      spheres.push_back(sphereJson(entry.name, world.sphere(entry.id)));
    } else {
      drape::SphereState culled = entry.state;
      culled.active = false;
      spheres.push_back(sphereJson(entry.name, culled));
    }
  }
  document["spheres"] = std::move(spheres);
  // Only with colliders, so that the dump of a scene without them is what it always was.
  if (!scene.colliders.empty()) {
    Json colliders = Json::array();
    for (std::size_t i = 0; i < scene.colliders.size() && i < sceneWorld.colliders.size(); ++i)
      colliders.push_back(colliderJson(scene.colliders[i], world.collider(sceneWorld.colliders[i])));
    document["colliders"] = std::move(colliders);
  }
  return document.dump() + "\n";
}

}  // namespace drape_scene
