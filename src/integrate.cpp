#include "integrate.h"

namespace drape {
namespace {

// One component of every particle; written as a branch-free loop over packed arrays so that it
// vectorises: a pinned particle (inverse mass 0) takes a zero step and keeps no carry. The step is
// (acceleration + own[k]) dt^2 with a particle's own acceleration (kOwn), acceleration dt^2 without.
template <bool kOwn>
void componentLoop(float* __restrict x, float* __restrict previous, float* __restrict carry,
                   const float* __restrict inverseMass, const float* __restrict own, std::size_t count,
                   float acceleration, float dt2, float keep) {
  const float uniformStep = acceleration * dt2;
  for (std::size_t k = 0; k < count; ++k) {
    const float current = x[k];
    const float movable = inverseMass[k] > 0.0f ? 1.0f : 0.0f;
    const float step = kOwn ? (acceleration + own[k]) * dt2 : uniformStep;
    // The displacement is (x - x_prev) * keep, a whole number of the position's rounding steps when
    // keep is 1, plus the fine part: it is never rounded to one float, so that the fine part keeps
    // an acceleration far below the rounding step.
    const float coarse = movable * ((current - previous[k]) * keep);
    const float fine = movable * (carry[k] * keep + step);
    const float next = current + (coarse + fine);
    x[k] = next;
    previous[k] = current;
    carry[k] = (coarse - (next - current)) + fine;  // next - current and the difference are exact
  }
}

void integrateComponent(float* x, float* previous, float* carry, const float* inverseMass, const float* own,
                        std::size_t count, float acceleration, float dt2, float keep) {
  if (own == nullptr)
    componentLoop<false>(x, previous, carry, inverseMass, own, count, acceleration, dt2, keep);
  else
    componentLoop<true>(x, previous, carry, inverseMass, own, count, acceleration, dt2, keep);
}

}  // namespace

void integrateCloth(Cloth& cloth, Vec3 acceleration, ParticleAccelerations perParticle, float dt, float keep,
                    ThreadPool& pool) {
  ParticleArrays& p = cloth.particles;
  const float dt2 = dt * dt;
  const auto from = [](const float* own, std::uint32_t begin) { return own == nullptr ? own : own + begin; };
  parallelMaxOverRange(pool, splitsNow(cloth, pool), static_cast<std::uint32_t>(p.size()),
                       [&](std::uint32_t begin, std::uint32_t end) {
                         const std::size_t count = end - begin;
                         const float* w = p.inverseMass.data() + begin;
                         integrateComponent(p.x.data() + begin, p.previousX.data() + begin, p.carryX.data() + begin, w,
                                            from(perParticle.x, begin), count, acceleration.x, dt2, keep);
                         integrateComponent(p.y.data() + begin, p.previousY.data() + begin, p.carryY.data() + begin, w,
                                            from(perParticle.y, begin), count, acceleration.y, dt2, keep);
                         integrateComponent(p.z.data() + begin, p.previousZ.data() + begin, p.carryZ.data() + begin, w,
                                            from(perParticle.z, begin), count, acceleration.z, dt2, keep);
                         return 0.0f;
                       });
}

void integrateSpheres(SpherePool& spheres, Vec3 acceleration, float dt, float keep) {
  // Free slots are swept too: a branch-free loop over slotsInUse is cheaper than skipping them, and a
  // free slot has inverse mass 0, so it stays where it is.
  const float dt2 = dt * dt;
  const std::size_t count = spheres.slotsInUse;
  const float* w = spheres.inverseMass.data();
  integrateComponent(spheres.x.data(), spheres.previousX.data(), spheres.carryX.data(), w, nullptr, count,
                     acceleration.x, dt2, keep);
  integrateComponent(spheres.y.data(), spheres.previousY.data(), spheres.carryY.data(), w, nullptr, count,
                     acceleration.y, dt2, keep);
  integrateComponent(spheres.z.data(), spheres.previousZ.data(), spheres.carryZ.data(), w, nullptr, count,
                     acceleration.z, dt2, keep);
}

void integrateSphere(SpherePool& spheres, std::uint32_t k, Vec3 acceleration, float dt, float keep) {
  const float dt2 = dt * dt;
  const float* w = spheres.inverseMass.data() + k;
  integrateComponent(spheres.x.data() + k, spheres.previousX.data() + k, spheres.carryX.data() + k, w, nullptr, 1,
                     acceleration.x, dt2, keep);
  integrateComponent(spheres.y.data() + k, spheres.previousY.data() + k, spheres.carryY.data() + k, w, nullptr, 1,
                     acceleration.y, dt2, keep);
  integrateComponent(spheres.z.data() + k, spheres.previousZ.data() + k, spheres.carryZ.data() + k, w, nullptr, 1,
                     acceleration.z, dt2, keep);
}

Vec3 displacementFor(Vec3 velocity, Vec3 acceleration, float dt) {
  return velocity * dt - acceleration * (0.5f * dt * dt);
}

}  // namespace drape
