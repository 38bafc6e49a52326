#pragma once
// All spheres of a world in fixed-capacity packed arrays. A slot is live or free; a freed slot is
// reused by the next spawn with its generation bumped, so old handles become stale.

#include <cstdint>
#include <vector>

#include "aligned_array.h"
#include "drape/ids.h"
#include "drape/math.h"

namespace drape {

struct SpherePool {
  SpherePool() = default;
  explicit SpherePool(int capacity);

  int capacity() const { return static_cast<int>(x.size()); }
  bool isLive(SphereId id) const {
    return id.index < x.size() && live[id.index] != 0 && generation[id.index] == id.generation;
  }
  Vec3 position(std::uint32_t k) const { return {x[k], y[k], z[k]}; }
  Vec3 previousPosition(std::uint32_t k) const { return {previousX[k], previousY[k], previousZ[k]}; }
  void moveBy(std::uint32_t k, Vec3 d) {
    x[k] += d.x;
    y[k] += d.y;
    z[k] += d.z;
  }

  // Takes a free slot (the most recently freed first); returns an invalid id when all are live.
  // displacement: how far it moved over the substep before (velocity * dt, as displacementFor).
  SphereId spawn(Vec3 position, Vec3 displacement, float radius, float mass, float restitution, CannonId cannon,
                 int shot);
  void release(std::uint32_t k);

  AlignedArray<float> x, y, z;
  AlignedArray<float> previousX, previousY, previousZ;
  AlignedArray<float> carryX, carryY, carryZ;  // as ParticleArrays: displacement below the rounding
  AlignedArray<float> radius;                  // metres
  AlignedArray<float> inverseMass;             // 1/kg
  AlignedArray<float> restitution;             // coefficient of restitution, 0 to 1
  AlignedArray<float> restSeconds;             // how long it has lain still on the ground
  // Sleeping (sleeping.h): a sleeping sphere has inverse mass 0, as a free slot, so integration leaves
  // it where it is; its own is kept in sleepingInverseMass. stillSteps counts the steps in a row it
  // was slower than WorldDef::restSpeed.
  AlignedArray<std::uint8_t> asleep;
  AlignedArray<float> sleepingInverseMass;
  AlignedArray<std::uint32_t> stillSteps;
  AlignedArray<std::uint8_t> live;
  AlignedArray<std::uint32_t> generation;
  AlignedArray<std::uint32_t> cannon;  // CannonId::index of the cannon that fired it
  AlignedArray<std::int32_t> shot;
  std::vector<std::uint32_t> freeSlots;  // reserved to capacity: push and pop never allocate
  std::uint32_t slotsInUse = 0;          // slots [0, slotsInUse) have ever been live
  int liveCount = 0;
};

}  // namespace drape
