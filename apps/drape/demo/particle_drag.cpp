#include "particle_drag.h"

#include "demo_input.h"

namespace drape_demo {

drape::Vec3 dragStepTarget(drape::Vec3 from, drape::Vec3 to, float timestep, float maxSpeed) {
  const drape::Vec3 move = to - from;
  const float most = maxSpeed * timestep;
  const float distance = drape::length(move);
  if (!(distance > most)) return to;
  return from + move * (most / distance);
}

namespace {

drape::Vec3 particlePosition(const drape::World& world, drape::ClothId cloth, int particle) {
  const drape::ClothView view = world.cloth(cloth);
  const auto k = static_cast<std::size_t>(particle);
  return {view.x[k], view.y[k], view.z[k]};
}

}  // namespace

ParticleDrag::ParticleDrag(drape::World& world, drape::ClothId cloth, int particle, drape::Vec3 planeNormal)
    : cloth_(cloth), particle_(particle), planeNormal_(planeNormal) {
  target_ = particlePosition(world, cloth, particle);
  const int held[] = {particle};
  // The frame's origin is the particle, unturned: moving the frame moves the particle by as much.
  attachment_ = world.attach(cloth, held, drape::Transform{target_, {}});
}

void ParticleDrag::follow(const drape_render::Ray& ray) {
  if (const std::optional<drape::Vec3> point = intersectPlane(ray, target_, planeNormal_)) target_ = *point;
}

void ParticleDrag::beforeStep(drape::World& world) const {
  const drape::Vec3 from = world.attachmentTransform(attachment_).position;
  world.moveAttachment(attachment_, {dragStepTarget(from, target_, world.def().timestep, kMaxDragSpeed), {}});
}

void ParticleDrag::showWhilePaused(drape::World& world) const { world.setParticle(cloth_, particle_, target_, true); }

void ParticleDrag::release(drape::World& world) const { world.detach(attachment_); }

}  // namespace drape_demo
