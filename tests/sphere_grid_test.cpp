// The broad phase's grid: every overlapping pair found, and boxes with non-finite or overflowing
// bounds (a state the step reports as non-finite) handled without undefined behaviour or a hang.

#include "sphere_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace drape {
namespace {

std::vector<std::uint32_t> candidatesOf(SphereGrid& grid, const Aabb& box) {
  std::vector<std::uint32_t> found;
  grid.forEachCandidate(box, [&](std::uint32_t sphere) { found.push_back(sphere); });
  return found;
}

TEST(SphereGrid, FindsTheBoxesAQueryOverlapsWithinTheirCells) {
  const std::vector<Aabb> boxes = {
      {{0, 0, 0}, {1, 1, 1}}, {{0.5f, 0.5f, 0.5f}, {1.5f, 1.5f, 1.5f}}, {{10, 10, 10}, {11, 11, 11}}};
  const std::vector<std::uint32_t> spheres = {0, 1, 2};
  SphereGrid grid(3);
  grid.build(spheres, boxes.data(), 1.01f);
  EXPECT_EQ(candidatesOf(grid, boxes[0]), (std::vector<std::uint32_t>{0, 1}));
  const std::vector<std::uint32_t> far = candidatesOf(grid, boxes[2]);
  EXPECT_NE(std::find(far.begin(), far.end(), 2u), far.end());
}

// A NaN box made the build loop from INT_MIN (the float-to-int cast of NaN is undefined) and never
// return; an infinite or 3e38 m one overflowed the cast as well. They are inserted into a bounded
// number of cells, and the finite boxes are still found.
TEST(SphereGrid, NonFiniteAndOverflowingBoxesNeitherHangNorHideTheOthers) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<Aabb> boxes = {
      {{0, 0, 0}, {1, 1, 1}},          {{nan, nan, nan}, {nan, nan, nan}},
      {{nan, 0, 0}, {1, 1, 1}},        {{0, 0, 0}, {inf, inf, inf}},
      {{-inf, -inf, -inf}, {0, 0, 0}}, {{3e38f, 3e38f, 3e38f}, {3.4e38f, 3.4e38f, 3.4e38f}}};
  const std::vector<std::uint32_t> spheres = {0, 1, 2, 3, 4, 5};
  SphereGrid grid(static_cast<int>(spheres.size()));
  grid.build(spheres, boxes.data(), 1.01f);
  for (const Aabb& box : boxes) (void)candidatesOf(grid, box);  // terminates
  const std::vector<std::uint32_t> found = candidatesOf(grid, boxes[0]);
  EXPECT_NE(std::find(found.begin(), found.end(), 0u), found.end());
  // A cell size that is itself not finite (from a non-finite box) still terminates.
  grid.build(spheres, boxes.data(), nan);
  for (const Aabb& box : boxes) (void)candidatesOf(grid, box);
  grid.build(spheres, boxes.data(), inf);
  for (const Aabb& box : boxes) (void)candidatesOf(grid, box);
}

}  // namespace
}  // namespace drape
