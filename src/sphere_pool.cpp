#include "sphere_pool.h"

#include "integrate.h"

namespace drape {

SpherePool::SpherePool(int capacity)
    : x(capacity),
      y(capacity),
      z(capacity),
      previousX(capacity),
      previousY(capacity),
      previousZ(capacity),
      carryX(capacity),
      carryY(capacity),
      carryZ(capacity),
      radius(capacity),
      inverseMass(capacity),
      restitution(capacity),
      restSeconds(capacity),
      asleep(capacity),
      sleepingInverseMass(capacity),
      stillSteps(capacity),
      live(capacity),
      generation(capacity),
      cannon(capacity, UINT32_MAX),
      shot(capacity, -1) {
  freeSlots.reserve(static_cast<std::size_t>(capacity));
}

SphereId SpherePool::spawn(Vec3 position, Vec3 displacement, float sphereRadius, float mass, float bounce,
                           CannonId from, int shotIndex) {
  std::uint32_t k = 0;
  if (!freeSlots.empty()) {
    k = freeSlots.back();
    freeSlots.pop_back();
  } else if (slotsInUse < x.size()) {
    k = slotsInUse++;
  } else {
    return {};
  }
  x[k] = position.x;
  y[k] = position.y;
  z[k] = position.z;
  setDisplacement(x[k], displacement.x, previousX[k], carryX[k]);
  setDisplacement(y[k], displacement.y, previousY[k], carryY[k]);
  setDisplacement(z[k], displacement.z, previousZ[k], carryZ[k]);
  radius[k] = sphereRadius;
  inverseMass[k] = 1.0f / mass;
  restitution[k] = bounce;
  restSeconds[k] = 0.0f;
  asleep[k] = 0;
  stillSteps[k] = 0;
  live[k] = 1;
  cannon[k] = from.index;
  shot[k] = shotIndex;
  ++liveCount;
  return {k, generation[k]};
}

void SpherePool::release(std::uint32_t k) {
  live[k] = 0;
  inverseMass[k] = 0.0f;  // frozen: integration and contacts leave a free slot alone
  ++generation[k];
  --liveCount;
  freeSlots.push_back(k);
}

}  // namespace drape
