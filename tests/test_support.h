#pragma once
// Builders and measurements shared by the library tests.

#include <algorithm>
#include <cmath>
#include <vector>

#include "cloth_side.h"
#include "drape/drape.h"

namespace drape::test {

// A world with no ground, standard gravity, 60 Hz, and the given relaxation settings.
inline WorldDef makeWorldDef(int iterations = 10, int substeps = 1, float tolerance = 0.0f) {
  WorldDef def;
  def.solver.iterations = iterations;
  def.solver.substeps = substeps;
  def.solver.tolerance = tolerance;
  return def;
}

// A vertical square cloth in the plane z = originZ, top edge at y = top, centred on x = 0.
inline ClothDef makeCurtain(int resolution, float size, float top, PinPattern pins, float originZ = 0.0f) {
  ClothDef def;
  def.origin = {-size / 2, top, originZ};
  def.axisU = {1, 0, 0};
  def.axisV = {0, -1, 0};
  def.sizeU = def.sizeV = size;
  def.resolutionU = def.resolutionV = resolution;
  def.mass = 1.0f;
  def.pinned = pinnedParticles(pins, resolution, resolution);
  return def;
}

// A horizontal square cloth at y = height, centred on x = z = 0, 1 kg.
inline ClothDef makeSheet(int resolution, float size, float height, PinPattern pins) {
  ClothDef def = makeCurtain(resolution, size, height, pins);
  def.origin = {-size / 2, height, -size / 2};
  def.axisV = {0, 0, 1};
  return def;
}

// Appends a cloth's positions to state, all x, then all y, then all z: what the same-bytes tests
// compare.
inline void appendPositions(const ClothView& view, std::vector<float>& state) {
  state.insert(state.end(), view.x.begin(), view.x.end());
  state.insert(state.end(), view.y.begin(), view.y.end());
  state.insert(state.end(), view.z.begin(), view.z.end());
}

// Every particle on the border of the grid.
inline std::vector<GridIndex> borderParticles(int resolution) {
  std::vector<GridIndex> border;
  for (int j = 0; j < resolution; ++j) {
    for (int i = 0; i < resolution; ++i) {
      if (i == 0 || j == 0 || i == resolution - 1 || j == resolution - 1) border.push_back({i, j});
    }
  }
  return border;
}

inline Vec3 particle(const ClothView& view, std::size_t k) { return {view.x[k], view.y[k], view.z[k]}; }

inline Vec3 particleVelocity(const World& world, const ClothView& view, std::size_t k) {
  const Vec3 previous{view.previousX[k], view.previousY[k], view.previousZ[k]};
  return (particle(view, k) - previous) / world.substepSeconds();
}

// Total linear momentum of a cloth of total mass clothMass (equal particle masses; pinned ones have
// infinite mass and must not move, so they are left out).
inline Vec3 clothMomentum(const World& world, ClothId cloth, float clothMass) {
  const ClothView view = world.cloth(cloth);
  const float particleMass = clothMass / static_cast<float>(view.x.size());
  Vec3 momentum;
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    if (view.inverseMass[k] > 0.0f) momentum += particleVelocity(world, view, k) * particleMass;
  }
  return momentum;
}

inline float lowestParticle(const ClothView& view) { return *std::min_element(view.y.begin(), view.y.end()); }

}  // namespace drape::test
