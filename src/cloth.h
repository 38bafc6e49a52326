#pragma once
// One cloth in a world: its shared topology plus its own particle state, XPBD multipliers and the
// bounds the broad phase refreshes every substep.

#include <memory>
#include <vector>

#include "cloth_topology.h"
#include "drape/cloth_def.h"
#include "drape/math.h"
#include "particles.h"

namespace drape {

struct Cloth {
  std::shared_ptr<const ClothTopology> topology;
  ParticleArrays particles;
  AlignedArray<float> lambda;  // XPBD Lagrange multipliers, one per constraint, zeroed every substep
  std::array<ConstraintParams, kConstraintKindCount> params;
  float thickness = 0.0f;          // metres
  float windPerPressure = 0.0f;    // acceleration per unit of wind pressure: area / mass (m^2/kg)
  Aabb bounds;                     // of current and previous positions, refreshed per substep
  std::vector<Aabb> patchBounds;   // same, per patch of the topology

  bool isCompliant() const;  // some family has compliance > 0, so XPBD multipliers are needed
};

// Builds a cloth from a definition that passed checkClothDef.
Cloth makeCloth(const ClothDef& def);

// Refreshes bounds and patchBounds from the current and previous positions.
void updateClothBounds(Cloth& cloth);

}  // namespace drape
