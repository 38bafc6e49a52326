// A minimal use of the drape library: a cloth pinned along its top edge, a ball thrown into it,
// one second of simulation, and the positions printed.

#include <cstdio>

#include "drape/drape.h"

int main() {
  drape::WorldDef worldDef;  // 60 Hz, 10 iterations, gravity -y
  worldDef.ground = drape::GroundDef{0.0f, 0.5f};
  drape::World world(worldDef);

  drape::ClothDef clothDef;
  clothDef.origin = {-1.0f, 2.5f, 0.0f};
  clothDef.axisU = {1.0f, 0.0f, 0.0f};   // i runs to the right
  clothDef.axisV = {0.0f, -1.0f, 0.0f};  // j runs down
  clothDef.sizeU = clothDef.sizeV = 2.0f;
  clothDef.resolutionU = clothDef.resolutionV = 30;
  clothDef.mass = 1.0f;
  clothDef.pinned = drape::pinnedParticles(drape::PinPattern::FirstRow, 30, 30);
  const drape::ClothId cloth = world.addCloth(clothDef);

  const drape::SphereId ball = world.addSphere({{0.0f, 1.5f, 3.0f}, {0.0f, 1.0f, -8.0f}, 0.15f, 0.5f});

  for (int step = 0; step < 60; ++step) world.step();

  const drape::ClothView view = world.cloth(cloth);
  const int centre = (view.resolutionV / 2) * view.resolutionU + view.resolutionU / 2;
  std::printf("t = %.3f s\n", world.time());
  std::printf("cloth centre particle: (%.3f, %.3f, %.3f)\n", view.x[centre], view.y[centre], view.z[centre]);
  if (world.isActive(ball)) {
    const drape::SphereState s = world.sphere(ball);
    std::printf("sphere: position (%.3f, %.3f, %.3f), velocity (%.3f, %.3f, %.3f)\n", s.position.x, s.position.y,
                s.position.z, s.velocity.x, s.velocity.y, s.velocity.z);
  } else {
    std::printf("sphere: culled\n");
  }
  return 0;
}
