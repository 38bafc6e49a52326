#include "restitution.h"

#include <algorithm>
#include <cmath>

#include "integrate.h"

namespace drape {
namespace {

// A contact this far apart (relative to the radius) after the sweeps still counts as touching.
constexpr float kTouchSlack = 1e-3f;

// Adds `change` to a sphere's velocity, as a change of its displacement over the substep.
void changeVelocity(SpherePool& spheres, std::uint32_t k, Vec3 change, float dt) {
  const Vec3 d = change * dt;
  setDisplacement(spheres.x[k], spheres.x[k] - spheres.previousX[k] + spheres.carryX[k] + d.x, spheres.previousX[k],
                  spheres.carryX[k]);
  setDisplacement(spheres.y[k], spheres.y[k] - spheres.previousY[k] + spheres.carryY[k] + d.y, spheres.previousY[k],
                  spheres.carryY[k]);
  setDisplacement(spheres.z[k], spheres.z[k] - spheres.previousZ[k] + spheres.carryZ[k] + d.z, spheres.previousZ[k],
                  spheres.carryZ[k]);
}

// Velocity before the relaxation (from where integration put it) and now.
Vec3 velocityBefore(const SpherePool& spheres, const ContactSet& contacts, std::uint32_t k, float dt) {
  return (contacts.predicted[k] - spheres.previousPosition(k)) / dt;
}
Vec3 velocityNow(const SpherePool& spheres, std::uint32_t k, float dt) {
  const Vec3 carry{spheres.carryX[k], spheres.carryY[k], spheres.carryZ[k]};
  return (spheres.position(k) - spheres.previousPosition(k) + carry) / dt;
}

void bounceOffColliders(SpherePool& spheres, const ContactSet& contacts, const ColliderContactList& list,
                        std::span<const Collider> colliders, float threshold, float dt) {
  for (std::uint32_t i = 0; i < list.count; ++i) {
    const ColliderContact& contact = list.contacts[i];
    const std::uint32_t k = contact.body;
    const float e = std::max(spheres.restitution[k], colliders[contact.collider].restitution);
    if (e <= 0.0f) continue;
    const Vec3 n = contact.normal;
    const float gap = dot(n, spheres.position(k)) - contact.offset;
    if (gap > kTouchSlack * spheres.radius[k]) continue;
    // Relative to the surface, which moves by surfaceMotion over the substep.
    const Vec3 surface = contact.surfaceMotion / dt;
    const float closing = dot(velocityBefore(spheres, contacts, k, dt) - surface, n);
    if (closing >= -threshold) continue;
    const float now = dot(velocityNow(spheres, k, dt) - surface, n);
    changeVelocity(spheres, k, n * (-e * closing - now), dt);
  }
}

void bounceSpherePairs(SpherePool& spheres, const ContactSet& contacts, float threshold, float dt) {
  for (std::uint32_t i = 0; i < contacts.pairCount; ++i) {
    const auto [a, b] = contacts.pairs[i];
    const float e = std::max(spheres.restitution[a], spheres.restitution[b]);
    if (e <= 0.0f) continue;
    const Vec3 offset = spheres.position(b) - spheres.position(a);
    const float distance = length(offset);
    const float reach = spheres.radius[a] + spheres.radius[b];
    if (distance > reach * (1.0f + kTouchSlack) || distance <= 0.0f) continue;
    const Vec3 n = offset / distance;
    const float closing = dot(velocityBefore(spheres, contacts, b, dt) - velocityBefore(spheres, contacts, a, dt), n);
    if (closing >= -threshold) continue;
    const float now = dot(velocityNow(spheres, b, dt) - velocityNow(spheres, a, dt), n);
    const float wa = spheres.inverseMass[a], wb = spheres.inverseMass[b];
    const float change = (-e * closing - now) / (wa + wb);
    changeVelocity(spheres, a, n * (-wa * change), dt);
    changeVelocity(spheres, b, n * (wb * change), dt);
  }
}

}  // namespace

void bounceSpheres(SpherePool& spheres, const ContactSet& contacts, const ColliderContactList& colliderContacts,
                   std::span<const Collider> colliders, Vec3 gravity, float dt) {
  const float threshold = 2.0f * length(gravity) * dt;
  bounceOffColliders(spheres, contacts, colliderContacts, colliders, threshold, dt);
  bounceSpherePairs(spheres, contacts, threshold, dt);
}

}  // namespace drape
