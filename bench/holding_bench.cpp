// drape_holding_bench: issue 9, "cloth that holds". Five cases, each timed per step and reporting
// what the cloth did as counters, so that a change to the solver shows its cost and its effect in
// the same run:
//
//   curtain_stretch/n:N          issue 4's curtain (curtain.h) with damping, settled 3 s: how far its
//                                structural links stretch under its own weight;
//   curtain_impact/n:256         the same curtain, a 0.1 kg ball shot into it at 50 m/s every 0.5 s:
//                                the worst stretch during the impacts, and whether a ball went through;
//   net_heavy_ball/n:N/kg:M      the seed net (3 m, 2 kg, corners pinned) and one heavy ball dropped on
//                                it: where the ball is after 4 s (held, on the ground, culled);
//   fast_shot/kg:M/speed:300     a 30 x 30 curtain pinned along its top row, a 4 cm ball shot at it at
//                                300 m/s (5 m a step) every 0.5 s: whether it went through;
//   free_shot/kg:M/speed:V       the same cloth with nothing pinned and no gravity, one shot at its
//                                centre: whether it went through, and how well momentum is kept.
//
// The figures are reported, not checked (tests/holding_test.cpp checks what is guaranteed): some cases
// still fail physically (the stretch during an impact into the 256 curtain, a shot into a curtain
// still swinging from the one before), and the benchmark is there to measure how far. The method is
// in bench/README.md.
//
// Run:  build/release/bench/drape_holding_bench --benchmark_counters_tabular=true
// CSV:  build/release/bench/drape_holding_bench --benchmark_out=FILE.csv --benchmark_out_format=csv

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "benchmark_main.h"
#include "cloth_side.h"
#include "curtain.h"
#include "drape/drape.h"
#include "step_counters.h"

namespace {

using drape::Vec3;

constexpr float kDamping = 0.5f;          // 1/s: the swing of a settling cloth dies down in seconds
constexpr int kCurtainSettleSteps = 180;  // 3 s: with kDamping the curtain hangs nearly still after it
constexpr int kStretchSteps = 120;        // timed steps of curtain_stretch: the same 5 s simulated at every N
constexpr int kShotSteps = 30;            // 0.5 s between shots: the ball has hit and gone, or been caught
constexpr int kShots = 4;                 // shots per shooting benchmark
constexpr int kNetDropSteps = 240;        // 4 s: the ball has landed and come to rest, or fallen through
constexpr int kNetDrops = 2;              // drops per net benchmark (deterministic: both end the same)

// --- What the cloth did -------------------------------------------------------------------------

// Relative stretch of the structural links (i,j)-(i+1,j) and (i,j)-(i,j+1), rest length `rest`.
struct Stretch {
  double worst = 0.0;  // largest (l - r) / r: stretching only, compression does not count
  double mean = 0.0;   // mean |l - r| / r
};

Stretch structuralStretch(const drape::ClothView& view, float rest) {
  double worst = std::numeric_limits<double>::lowest(), sum = 0.0;
  int links = 0;
  auto link = [&](std::size_t a, std::size_t b) {
    const Vec3 d{view.x[b] - view.x[a], view.y[b] - view.y[a], view.z[b] - view.z[a]};
    const double strain = (static_cast<double>(drape::length(d)) - rest) / rest;
    worst = std::max(worst, strain);
    sum += std::fabs(strain);
    ++links;
  };
  const auto nu = static_cast<std::size_t>(view.resolutionU), nv = static_cast<std::size_t>(view.resolutionV);
  for (std::size_t j = 0; j < nv; ++j) {
    for (std::size_t i = 0; i < nu; ++i) {
      if (i + 1 < nu) link(j * nu + i, j * nu + i + 1);
      if (j + 1 < nv) link(j * nu + i, (j + 1) * nu + i);
    }
  }
  return {worst, sum / links};
}

// Spacing of an n x n cloth of side `size`: the rest length of its structural links.
float restSpacing(float size, int n) { return size / static_cast<float>(n - 1); }

// --- Counters -----------------------------------------------------------------------------------

// Time and sphere figures of timed steps, added up step by step (the loops pause timing in between).
struct StepTally {
  double seconds = 0.0;
  double contacts = 0.0, liveSum = 0.0;
  int liveMost = 0, liveEnd = 0, fired = 0;

  drape::StepResult step(drape::World& world) {
    const double start = curtain::nowSeconds();
    const drape::StepResult result = world.step();
    seconds += curtain::nowSeconds() - start;
    contacts += result.contacts;
    liveSum += result.liveSpheres;
    liveMost = std::max(liveMost, result.liveSpheres);
    liveEnd = result.liveSpheres;
    return result;
  }
};

// The physical counters. Every benchmark reports all of them (Google Benchmark's CSV writer needs the
// same counters in every run): those a case does not measure are 0.
struct HoldingFigures {
  Stretch stretch;                         // of the cloth after the timed steps
  double worstStretchDuringImpact = 0.0;   // shots: largest Stretch::worst after any step
  double worstStretchWhileTouching = 0.0;  // shots: the same over the steps that ended with contacts
  double substepsMost = 0.0;               // shots: most substeps a step was cut into (StepResult::substeps)
  bool through = false;                    // shots: a ball ended a step behind the cloth
  double ballHeight = 0.0;                 // net: ball centre y after the drop (0 if culled)
  double ballSpeed = 0.0;                  // net: ball speed after the drop (0 if culled)
  bool culled = false;                     // net: the ball was culled during the drop
  double lowestParticle = 0.0;             // net: lowest cloth particle y after the drop
  double momentumError = 0.0;              // free shot: largest |p(sphere) + p(cloth) - p(shot)| / |p(shot)|
};

void setCounters(benchmark::State& state, StepFigures steps, const StepTally& tally, const HoldingFigures& holding) {
  const double iterations = static_cast<double>(state.iterations());
  steps.spheresFired = tally.fired;
  steps.spheresLiveMax = tally.liveMost;
  steps.spheresLiveMean = tally.liveSum / iterations;
  steps.spheresLiveEnd = tally.liveEnd;
  steps.contactsMean = tally.contacts / iterations;
  setStepCounters(state, steps);
  state.counters["worst_stretch"] = holding.stretch.worst;
  state.counters["mean_stretch"] = holding.stretch.mean;
  state.counters["worst_stretch_during_impact"] = holding.worstStretchDuringImpact;
  state.counters["worst_stretch_while_touching"] = holding.worstStretchWhileTouching;
  state.counters["substeps_most"] = holding.substepsMost;
  state.counters["through"] = holding.through;
  state.counters["ball_height"] = holding.ballHeight;
  state.counters["ball_speed"] = holding.ballSpeed;
  state.counters["culled"] = holding.culled;
  state.counters["lowest_particle"] = holding.lowestParticle;
  state.counters["momentum_error"] = holding.momentumError;
}

// --- Worlds -------------------------------------------------------------------------------------

// Issue 4's curtain (curtain.h: 2 m, 1 kg, two top corners pinned, structural + shear, rigid, 1 x 10
// sweeps, tolerance 0, no ground) with damping, settled for kCurtainSettleSteps.
struct Curtain {
  drape::World world{dampedCurtainWorld()};
  drape::ClothId cloth;

  explicit Curtain(int n) : cloth(world.addCloth(curtain::clothDef(n, false))) {
    for (int step = 0; step < kCurtainSettleSteps; ++step) world.step();
  }
  static drape::WorldDef dampedCurtainWorld() {
    drape::WorldDef def = curtain::worldDef(1);
    def.damping = kDamping;
    return def;
  }
};

// The seed net: 3 m x 3 m, 2 kg, horizontal at y = 1.5, pinned at its corners, bend links, ground,
// damping, the default solver; a ball of `kg` and 0.2 m dropped from rest 1.5 m above, off centre.
struct NetDrop {
  drape::World world{netWorld()};
  drape::ClothId cloth;
  drape::SphereId ball;

  NetDrop(int n, float kg)
      : cloth(world.addCloth(netCloth(n))), ball(world.addSphere({{0.2f, 3.0f, 0.1f}, {}, 0.2f, kg})) {}
  static constexpr float kSize = 3.0f;
  static drape::WorldDef netWorld() {
    drape::WorldDef def;
    def.ground = drape::GroundDef{0.0f, 0.5f};
    def.damping = kDamping;
    return def;
  }
  static drape::ClothDef netCloth(int n) {
    drape::ClothDef def;
    def.origin = {-0.5f * kSize, 1.5f, -0.5f * kSize};
    def.axisU = {1.0f, 0.0f, 0.0f};
    def.axisV = {0.0f, 0.0f, 1.0f};
    def.sizeU = def.sizeV = kSize;
    def.resolutionU = def.resolutionV = n;
    def.mass = 2.0f;
    def.pinned = drape::pinnedParticles(drape::PinPattern::Corners, n, n);
    return def;
  }
};

// --- Benchmarks ---------------------------------------------------------------------------------

void curtainStretch(benchmark::State& state, int n) {
  Curtain hanging(n);
  StepTally tally;
  for (auto _ : state) tally.step(hanging.world);
  HoldingFigures holding;
  holding.stretch = structuralStretch(hanging.world.cloth(hanging.cloth), restSpacing(curtain::kSize, n));
  setCounters(state, clothStepFigures(hanging.world, hanging.cloth, tally.seconds, curtain::kIterations), tally,
              holding);
}

// Steps `world`, timing only the steps: `shot` is placed before the first step and again every
// kShotSteps steps (the previous ball removed if it is still there); after every step, untimed, the
// cloth's worst stretch and whether the ball is behind the cloth.
void shootRepeatedly(benchmark::State& state, drape::World& world, drape::ClothId cloth, float rest,
                     const drape::SphereDef& shot, int sweepsPerStep) {
  StepTally tally;
  HoldingFigures holding;
  drape::SphereId ball = world.addSphere(shot);
  drape::test::SideWatch watch;
  watch.start(world.cloth(cloth), shot.position);
  tally.fired = 1;
  int step = 0;
  for (auto _ : state) {
    const drape::StepResult result = tally.step(world);
    state.PauseTiming();
    const drape::ClothView view = world.cloth(cloth);
    const double worst = structuralStretch(view, rest).worst;
    holding.worstStretchDuringImpact = std::max(holding.worstStretchDuringImpact, worst);
    if (result.contacts > 0) holding.worstStretchWhileTouching = std::max(holding.worstStretchWhileTouching, worst);
    holding.substepsMost = std::max(holding.substepsMost, static_cast<double>(result.substeps));
    if (world.isActive(ball)) watch.observe(view, world.sphere(ball).position);
    holding.through = holding.through || watch.through;
    if (++step % kShotSteps == 0 && step < state.max_iterations) {
      if (world.isActive(ball)) world.removeSphere(ball);
      ball = world.addSphere(shot);
      watch.start(world.cloth(cloth), shot.position);
      ++tally.fired;
    }
    state.ResumeTiming();
  }
  holding.stretch = structuralStretch(world.cloth(cloth), rest);
  setCounters(state, clothStepFigures(world, cloth, tally.seconds, sweepsPerStep), tally, holding);
}

void curtainImpact(benchmark::State& state, int n) {
  Curtain hanging(n);
  // 0.1 kg, 5 cm, 50 m/s, from 1 m in front of the curtain's centre.
  const drape::SphereDef shot{{0.0f, 1.0f, 1.0f}, {0.0f, 0.0f, -50.0f}, 0.05f, 0.1f};
  shootRepeatedly(state, hanging.world, hanging.cloth, restSpacing(curtain::kSize, n), shot, curtain::kIterations);
}

void fastShot(benchmark::State& state, float kg, float speed) {
  // Like the seed scene's cloth: 30 x 30, 2 m, 1 kg, pinned along its top row, bend links, default world
  // (1 x 10 sweeps, tolerance 0.001, no damping or ground); settled as issue 4's curtain.
  constexpr int kN = 30;
  drape::World world{drape::WorldDef{}};
  drape::ClothDef def = curtain::clothDef(kN, true);
  def.pinned = drape::pinnedParticles(drape::PinPattern::FirstRow, kN, kN);
  const drape::ClothId cloth = world.addCloth(def);
  for (int step = 0; step < curtain::kSettleSteps; ++step) world.step();
  // 4 cm, from 0.5 m in front of the cloth's centre.
  const drape::SphereDef shot{{0.0f, 1.0f, 0.5f}, {0.0f, 0.0f, -speed}, 0.04f, kg};
  shootRepeatedly(state, world, cloth, restSpacing(curtain::kSize, kN), shot, world.def().solver.iterations);
}

void freeShot(benchmark::State& state, float kg, float speed) {
  // fast_shot's cloth (bend links too), free: no pins, no gravity, and bounds that let the cloth
  // travel with the ball; a 4 cm ball shot square at its centre vertex from 0.3 m.
  constexpr int kN = 30;
  drape::WorldDef def;
  def.gravity = {};
  def.bounds = {{-1e3f, -1e3f, -1e3f}, {1e3f, 1e3f, 1e3f}};
  drape::World world{def};
  drape::ClothDef clothDef = curtain::clothDef(kN, true);
  clothDef.pinned.clear();
  const drape::ClothId cloth = world.addCloth(clothDef);
  const drape::ClothView start = world.cloth(cloth);
  const std::size_t centre = start.x.size() / 2 + kN / 2;
  const drape::SphereDef shot{
      {start.x[centre], start.y[centre], start.z[centre] + 0.3f}, {0.0f, 0.0f, -speed}, 0.04f, kg};
  const drape::SphereId ball = world.addSphere(shot);
  drape::test::SideWatch watch;
  watch.start(world.cloth(cloth), shot.position);
  StepTally tally;
  tally.fired = 1;
  HoldingFigures holding;
  const float rest = restSpacing(curtain::kSize, kN);
  const double shotMomentum = static_cast<double>(kg) * speed;
  for (auto _ : state) {
    const drape::StepResult result = tally.step(world);
    state.PauseTiming();
    holding.substepsMost = std::max(holding.substepsMost, static_cast<double>(result.substeps));
    const drape::ClothView view = world.cloth(cloth);
    holding.worstStretchDuringImpact = std::max(holding.worstStretchDuringImpact, structuralStretch(view, rest).worst);
    if (world.isActive(ball)) {
      const drape::SphereState s = world.sphere(ball);
      watch.observe(view, s.position);
      holding.through = holding.through || watch.through;
      Vec3 momentum = s.velocity * kg;
      const float particleMass = clothDef.mass / static_cast<float>(view.x.size());
      for (std::size_t k = 0; k < view.x.size(); ++k) {
        const Vec3 moved{view.x[k] - view.previousX[k], view.y[k] - view.previousY[k], view.z[k] - view.previousZ[k]};
        momentum += moved * (particleMass / world.substepSeconds());
      }
      const double error = drape::length(momentum - shot.velocity * kg) / shotMomentum;
      holding.momentumError = std::max(holding.momentumError, error);
    }
    state.ResumeTiming();
  }
  holding.stretch = structuralStretch(world.cloth(cloth), rest);
  setCounters(state, clothStepFigures(world, cloth, tally.seconds, world.def().solver.iterations), tally, holding);
}

void netHeavyBall(benchmark::State& state, int n, float kg) {
  NetDrop drop(n, kg);
  StepTally tally;
  HoldingFigures holding;
  int step = 0;
  for (auto _ : state) {
    tally.step(drop.world);
    if (++step % kNetDropSteps != 0) continue;
    // The drop is over: note where the ball and the net are, then start again from a fresh world.
    state.PauseTiming();
    const bool active = drop.world.isActive(drop.ball);
    const drape::SphereState ball = active ? drop.world.sphere(drop.ball) : drape::SphereState{};
    const drape::ClothView view = drop.world.cloth(drop.cloth);
    holding.culled = !active;
    holding.ballHeight = ball.position.y;
    holding.ballSpeed = drape::length(ball.velocity);
    holding.lowestParticle = *std::min_element(view.y.begin(), view.y.end());
    holding.stretch = structuralStretch(view, restSpacing(NetDrop::kSize, n));
    ++tally.fired;
    if (step < state.max_iterations) drop = NetDrop(n, kg);
    state.ResumeTiming();
  }
  const drape::SolverSettings& solver = drop.world.def().solver;
  setCounters(state, clothStepFigures(drop.world, drop.cloth, tally.seconds, solver.substeps * solver.iterations),
              tally, holding);
}

// "0.01", "10": a number as a benchmark name shows it.
std::string label(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

template <typename Function, typename... Args>
void registerCase(const std::string& name, int steps, Function function, Args... args) {
  // A fixed number of steps: the physical counters are for the same simulated time whatever the flags.
  benchmark::RegisterBenchmark(name.c_str(), function, args...)
      ->Iterations(steps)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

void registerHolding() {
  for (const int n : {30, 64, 128, 256, 1024})
    registerCase("curtain_stretch/n:" + std::to_string(n), kStretchSteps, curtainStretch, n);
  registerCase("curtain_impact/n:256", kShots * kShotSteps, curtainImpact, 256);
  for (const int n : {30, 64, 128}) {
    for (const float kg : {2.0f, 10.0f, 50.0f}) {
      registerCase("net_heavy_ball/n:" + std::to_string(n) + "/kg:" + label(kg), kNetDrops * kNetDropSteps,
                   netHeavyBall, n, kg);
    }
  }
  for (const float kg : {0.01f, 10.0f}) {
    registerCase("fast_shot/kg:" + label(kg) + "/speed:300", kShots * kShotSteps, fastShot, kg, 300.0f);
  }
  for (const auto& [kg, speed] : {std::pair{0.1f, 100.0f}, std::pair{1.0f, 14.0f}, std::pair{10.0f, 300.0f}}) {
    registerCase("free_shot/kg:" + label(kg) + "/speed:" + label(speed), 2 * kShotSteps, freeShot, kg, speed);
  }
}

}  // namespace

int main(int argc, char** argv) { return runBenchmarks(argc, argv, registerHolding); }
