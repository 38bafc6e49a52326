// "Cloth on colliders" (issue 12), part of drape_curtain_bench: an N x N tablecloth, 2 m x 2 m,
// dropped on a table (a box) with a capsule and a sphere on it and a mesh plate beside it, all
// above the ground, next to the same cloth falling with no collider at all, and lying on the ground
// alone (colliders:2; its start 1.1 m up, it lands within the settling steps). After kSettleSteps the
// cloth lies on the colliders and kTimedSteps are timed. The free fall is no cheaper for the solver
// (its sweeps are the same work), so the difference of the two is what the colliders cost: finding
// the particles near each collider, their nearest surface points and the planes' projections.

#include <benchmark/benchmark.h>

#include <cstddef>

#include "curtain.h"
#include "drape/drape.h"
#include "step_counters.h"

namespace {

constexpr int kSettleSteps = 90;  // 1.5 s: the cloth lands and drapes
constexpr int kTimedSteps = 60;

drape::ClothDef tableclothDef(int n) {
  drape::ClothDef cloth;
  cloth.origin = {-1.0f, 1.1f, -1.0f};
  cloth.axisU = {1.0f, 0.0f, 0.0f};
  cloth.axisV = {0.0f, 0.0f, 1.0f};
  cloth.sizeU = cloth.sizeV = 2.0f;
  cloth.resolutionU = cloth.resolutionV = n;
  cloth.mass = 1.0f;
  return cloth;
}

void addTable(drape::World& world) {
  drape::ColliderDef table;
  table.shape = drape::BoxShape{{0.6f, 0.45f, 0.6f}};
  table.transform.position = {0.0f, 0.45f, 0.0f};
  world.addCollider(table);
  drape::ColliderDef roll;
  roll.shape = drape::CapsuleShape{0.08f, 0.3f};
  roll.transform = {{0.2f, 0.98f, 0.0f}, drape::axisAngle({0.0f, 0.0f, 1.0f}, 1.5707964f)};
  world.addCollider(roll);
  drape::ColliderDef bowl;
  bowl.shape = drape::SphereShape{0.12f};
  bowl.transform.position = {-0.3f, 1.02f, 0.25f};
  world.addCollider(bowl);
  drape::ColliderDef shelf;
  shelf.shape = drape::TriangleMeshShape{
      {{-0.4f, 0.0f, -0.3f}, {0.4f, 0.0f, -0.3f}, {0.4f, 0.0f, 0.3f}, {-0.4f, 0.0f, 0.3f}}, {0, 1, 2, 0, 2, 3}, 0.01f};
  shelf.transform.position = {0.0f, 0.5f, 0.95f};
  world.addCollider(shelf);
}

void clothOnColliders(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  // 0: nothing under the cloth; 1: the table and what is on it; 2: the ground alone (it lands on it).
  const int colliders = static_cast<int>(state.range(1));
  drape::WorldDef def = curtain::worldDef(1);
  if (colliders == 2) def.ground = drape::GroundDef{};
  drape::World world(def);
  if (colliders == 1) addTable(world);
  const drape::ClothId cloth = world.addCloth(tableclothDef(n));
  for (int step = 0; step < kSettleSteps; ++step) world.step();
  const double start = curtain::nowSeconds();
  for (auto _ : state) world.step();
  const double seconds = curtain::nowSeconds() - start;
  StepFigures figures = clothStepFigures(world, cloth, seconds, curtain::kIterations);
  setStepCounters(state, figures);
  // Resting on the table, the middle of the cloth is on its top.
  const drape::ClothView view = world.cloth(cloth);
  const std::size_t middle =
      static_cast<std::size_t>(n / 2) * static_cast<std::size_t>(n) + static_cast<std::size_t>(n / 2);
  if (colliders == 1 && view.y[middle] < 0.85f) state.SkipWithError("the cloth fell through the table");
  if (colliders == 2 && view.y[middle] < 0.0f) state.SkipWithError("the cloth fell through the ground");
}

BENCHMARK(clothOnColliders)
    ->Name("cloth_on_colliders")
    ->ArgNames({"n", "colliders"})
    ->ArgsProduct({{64, 256}, {0, 1, 2}})
    ->Iterations(kTimedSteps)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
