// Drops a sphere onto the ground with the installed library; exits 0 if it lands and stays above it.
#include <drape/drape.h>

#include <cstdio>

int main() {
  drape::WorldDef def;
  def.ground = drape::GroundDef{0.0f, 0.5f};
  drape::World world(def);
  const drape::SphereId ball = world.addSphere({{0.0f, 1.0f, 0.0f}, {}, 0.1f, 1.0f});
  for (int step = 0; step < 120; ++step) world.step();
  const float y = world.sphere(ball).position.y;
  std::printf("ball at y = %.4f\n", y);
  return (y > 0.099f && y < 0.101f) ? 0 : 1;
}
