// "Resting balls" (issue 4: collision detection that scales), part of drape_curtain_bench: K balls
// lying on a horizontal N x N net, to show that contacts cost time in proportion to their number and
// not to the size of the cloth. The net is 4 m x 4 m, its border pinned, at y = 1.5 m; the balls
// (radius 0.06 m, 10 g; the net weighs 8 kg, so that even at N = 256 a particle is an eightieth of
// a ball: a much lighter one lets a ball push through the relaxation's 10 sweeps) start in a square
// grid just above it and are dropped. One substep, 10 sweeps, dt = 1/60, as the curtain. After
// kSettleSteps (the balls land and come to rest on the net, which its tethers across hold flat)
// kTimedSteps are timed; the `contacts` counter is the mean number of candidate contacts
// (sphere-triangle and sphere-sphere) per step. The marginal cost of a contact is
//     (ms_per_step(K balls) - ms_per_step(0 balls)) / contacts,
// which should be about the same for every N if the broad phase only visits patches near balls.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "curtain.h"
#include "drape/drape.h"
#include "step_counters.h"

namespace {

constexpr float kNetSize = 4.0f;      // metres
constexpr float kNetHeight = 1.5f;    // metres
constexpr float kBallRadius = 0.06f;  // metres
constexpr float kBallMass = 0.01f;    // kilograms
constexpr float kNetMass = 8.0f;      // kilograms
constexpr int kSettleSteps = 120;     // 2 s: the balls land and settle
constexpr int kTimedSteps = 60;

drape::ClothDef netDef(int n) {
  drape::ClothDef net;
  net.origin = {-0.5f * kNetSize, kNetHeight, -0.5f * kNetSize};
  net.axisU = {1.0f, 0.0f, 0.0f};
  net.axisV = {0.0f, 0.0f, 1.0f};
  net.sizeU = net.sizeV = kNetSize;
  net.resolutionU = net.resolutionV = n;
  net.mass = kNetMass;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i == 0 || j == 0 || i == n - 1 || j == n - 1) net.pinned.push_back({i, j});
    }
  }
  return net;
}

void restingBalls(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int balls = static_cast<int>(state.range(1));
  drape::WorldDef def = curtain::worldDef(1);
  def.maxSpheres = balls + 1;
  def.maxContacts = 512 * (balls + 1);  // a ball over a fine net touches a hundred triangles or more
  drape::World world(def);
  const drape::ClothId net = world.addCloth(netDef(n));
  // A square grid of balls over the middle 3 m of the net, 0.1 m above it.
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(balls))));
  for (int b = 0; b < balls; ++b) {
    const float spacing = 3.0f / static_cast<float>(side);
    const float x = -1.5f + spacing * (static_cast<float>(b % side) + 0.5f);
    const float z = -1.5f + spacing * (static_cast<float>(b / side) + 0.5f);
    world.addSphere({{x, kNetHeight + 0.1f, z}, {0.0f, 0.0f, 0.0f}, kBallRadius, kBallMass});
  }
  for (int step = 0; step < kSettleSteps; ++step) world.step();

  double contacts = 0.0;
  std::uint32_t flags = 0;
  const double start = curtain::nowSeconds();
  for (auto _ : state) {
    const drape::StepResult result = world.step();
    contacts += result.contacts;
    flags |= result.flags;
  }
  const double seconds = curtain::nowSeconds() - start;

  StepFigures figures = clothStepFigures(world, net, seconds, curtain::kIterations);
  figures.spheresLiveEnd = world.liveSphereCount();
  figures.spheresLiveMax = figures.spheresLiveEnd;
  figures.spheresLiveMean = figures.spheresLiveEnd;
  figures.contactsMean = contacts / static_cast<double>(state.iterations());
  setStepCounters(state, figures);
  std::vector<drape::SphereId> live(static_cast<std::size_t>(balls) + 1);
  live.resize(static_cast<std::size_t>(world.liveSpheres(live)));
  bool held = static_cast<int>(live.size()) == balls;
  for (drape::SphereId ball : live) held = held && world.sphere(ball).position.y > kNetHeight - 1.0f;
  if (!held) state.SkipWithError("a ball fell through or off the net");
  if ((flags & drape::kStepContactCapacity) != 0) state.SkipWithError("contacts were dropped: raise maxContacts");
}

BENCHMARK(restingBalls)
    ->Name("resting_balls")
    ->ArgNames({"n", "balls"})
    ->ArgsProduct({{64, 128, 256}, {0, 64, 256}})
    ->Iterations(kTimedSteps)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
