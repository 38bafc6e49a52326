// The hot path allocates nothing: World::step after set-up never calls operator new.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_support.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  ++g_allocations;
  const auto align = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace drape {
namespace {

TEST(Allocation, SteppingABusyWorldAllocatesNothing) {
  WorldDef def = test::makeWorldDef(10, 2, 1e-3f);
  def.ground = GroundDef{0.0f, 0.5f};
  def.cullRestSeconds = 0.2f;
  World world(def);
  world.addCloth(test::makeCurtain(30, 2.0f, 2.5f, PinPattern::FirstRow));
  CannonDef cannonDef;
  cannonDef.position = {0, 1.5f, 4};
  cannonDef.launch = {10.0f, 0.15f, 0.25f};
  for (int k = 0; k < 10; ++k) cannonDef.fireTimes.push_back(0.2f * static_cast<float>(k));
  const CannonId cannon = world.addCannon(cannonDef);
  world.step();  // first step: nothing lazy may remain after it
  const long before = g_allocations.load();
  for (int step = 0; step < 300; ++step) {
    world.step();
    if (step % 30 == 0) world.fire(cannon);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(world.stepCount(), 300);
}

}  // namespace
}  // namespace drape
