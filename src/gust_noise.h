#pragma once
// The gusts of GustDef: value noise over space and time. Every point (i, j, k) of a lattice of
// spacing lengthScale has, at every whole number n of periods, a vector whose components are drawn
// uniform in [-1, 1] from a hash of (seed, i, j, k, n); between lattice points and between periods
// the vectors are blended with smoothstep weights (C1: the wind has no kinks in space or time). The
// hash is integer arithmetic and the blend a fixed sequence of float operations, so the gusts are
// the same bytes on every machine and for every thread count.
//
// A wind field is evaluated at a triangle's centre for every triangle of every substep, so the field
// is built once per substep (the time blend is then fixed) and the evaluations of one thread remember
// the lattice cells they blended (GustCells): neighbouring triangles lie in a few cells and reuse
// their corners. A cloth rippling across a cell boundary goes back and forth between two cells, so
// one remembered cell was not enough (the wind cost more than the rest of the aerodynamics).

#include <cstdint>

#include "drape/math.h"
#include "drape/world_def.h"

namespace drape {

// The eight corners of one lattice cell, blended to one moment.
struct GustCell {
  bool filled = false;
  std::int64_t i = 0, j = 0, k = 0;
  Vec3 corner[8];  // corner (di, dj, dk) at index di + 2 dj + 4 dk
};

// Cells blended so far, each in the slot of its index's parity: the 2 x 2 x 2 cells around any
// point have slots of their own. A cache: reusing a cell gives exactly the values of blending it again.
struct GustCells {
  GustCell slot[8];
};

// The wind of an AirDef at one moment.
class WindField {
 public:
  WindField(const AirDef& air, double seconds);

  // Whether the wind is the same everywhere (no gusts): then at() is the mean wind.
  bool isSteady() const { return scale_ == 0.0f; }
  Vec3 mean() const { return mean_; }
  // The wind at a point, m/s; cells remembers the lattice cell around it for the next calls.
  Vec3 at(Vec3 position, GustCells& cells) const;

 private:
  void fill(GustCell& cell, std::int64_t i, std::int64_t j, std::int64_t k) const;

  Vec3 mean_;
  float scale_ = 0.0f;  // largest deviation of a component, m/s: amplitude x mean speed
  float inverseLength_ = 0.0f;
  std::uint32_t seed_ = 0;
  std::int64_t period_ = 0;  // the whole periods before now
  float timeWeight_ = 0.0f;  // smoothstep of the fraction of the current period
};

}  // namespace drape
