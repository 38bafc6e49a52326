#include "triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "../sphere_cloth.h"

namespace drape {
namespace {

constexpr std::uint32_t kLeafTriangles = 4;
// Deeper than any median-split tree of kMaxColliderTriangles (2^22 / 4 leaves is 20 levels); a query's
// stack holds one pending child per level.
constexpr int kMostDepth = 48;

Aabb boxOf(const Vec3* corners, std::uint32_t count) {
  Aabb box{corners[0], corners[0]};
  for (std::uint32_t k = 1; k < count; ++k) {
    box.min = {std::fmin(box.min.x, corners[k].x), std::fmin(box.min.y, corners[k].y),
               std::fmin(box.min.z, corners[k].z)};
    box.max = {std::fmax(box.max.x, corners[k].x), std::fmax(box.max.y, corners[k].y),
               std::fmax(box.max.z, corners[k].z)};
  }
  return box;
}

// Squared distance from p to the box (0 inside).
float distanceSquaredTo(const Aabb& box, Vec3 p) {
  const float dx = std::fmax(0.0f, std::fmax(box.min.x - p.x, p.x - box.max.x));
  const float dy = std::fmax(0.0f, std::fmax(box.min.y - p.y, p.y - box.max.y));
  const float dz = std::fmax(0.0f, std::fmax(box.min.z - p.z, p.z - box.max.z));
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

TriangleBvh::TriangleBvh(std::span<const Vec3> vertices, std::span<const std::uint32_t> triangles) {
  const auto count = static_cast<std::uint32_t>(triangles.size() / 3);
  corners_.resize(3 * static_cast<std::size_t>(count));
  std::vector<Vec3> centres(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    for (int c = 0; c < 3; ++c) corners_[3 * t + c] = vertices[triangles[3 * t + c]];
    centres[t] = (corners_[3 * t] + corners_[3 * t + 1] + corners_[3 * t + 2]) / 3.0f;
  }
  if (count == 0) return;
  nodes_.reserve(2 * static_cast<std::size_t>(count / kLeafTriangles + 1));
  build(0, count, centres, 0);
}

// Builds the subtree of triangles [begin, end), reordering them, and returns its node's index.
std::uint32_t TriangleBvh::build(std::uint32_t begin, std::uint32_t end, std::vector<Vec3>& centres, int depth) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({boxOf(&corners_[3 * static_cast<std::size_t>(begin)], 3 * (end - begin)), begin, end - begin});
  if (end - begin <= kLeafTriangles || depth + 1 >= kMostDepth) return index;
  const Aabb spread = boxOf(&centres[begin], end - begin);
  const Vec3 extent = spread.max - spread.min;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const auto key = [axis](Vec3 c) { return axis == 0 ? c.x : axis == 1 ? c.y : c.z; };
  // Sort a permutation so that centres and corners move together; ties by index keep it fixed.
  std::vector<std::uint32_t> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order.begin(), order.begin() + (middle - begin), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const float ka = key(centres[a]), kb = key(centres[b]);
    return ka < kb || (ka == kb && a < b);
  });
  std::vector<Vec3> movedCentres(end - begin), movedCorners(3 * static_cast<std::size_t>(end - begin));
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    movedCentres[k] = centres[order[k]];
    for (int c = 0; c < 3; ++c) movedCorners[3 * k + c] = corners_[3 * static_cast<std::size_t>(order[k]) + c];
  }
  std::copy(movedCentres.begin(), movedCentres.end(), centres.begin() + begin);
  std::copy(movedCorners.begin(), movedCorners.end(), corners_.begin() + 3 * static_cast<std::ptrdiff_t>(begin));
  nodes_[index].count = 0;
  build(begin, middle, centres, depth + 1);
  nodes_[index].first = build(middle, end, centres, depth + 1);
  return index;
}

float TriangleBvh::nearest(Vec3 query, float reach, Vec3& point, Vec3& faceNormal) const {
  if (nodes_.empty()) return -1.0f;
  float best = reach * reach;
  bool found = false;
  std::uint32_t stack[kMostDepth];
  int pending = 0;
  std::uint32_t node = 0;
  while (true) {
    const Node& n = nodes_[node];
    if (n.count > 0) {
      for (std::uint32_t t = n.first; t < n.first + n.count; ++t) {
        const Vec3* c = &corners_[3 * static_cast<std::size_t>(t)];
        const ClosestPoint closest = closestOnTriangle(c[0], c[1], c[2], query);
        const float squared = lengthSquared(query - closest.point);
        if (squared < best) {
          best = squared;
          found = true;
          point = closest.point;
          faceNormal = normalize(cross(c[1] - c[0], c[2] - c[0]));
        }
      }
    } else {
      // Nearer child first; the other waits on the stack if it may still hold something nearer.
      std::uint32_t near = node + 1, far = n.first;
      float nearDistance = distanceSquaredTo(nodes_[near].box, query),
            farDistance = distanceSquaredTo(nodes_[far].box, query);
      if (farDistance < nearDistance) std::swap(near, far), std::swap(nearDistance, farDistance);
      if (farDistance < best) stack[pending++] = far;
      if (nearDistance < best) {
        node = near;
        continue;
      }
    }
    // The next pending child that may still hold a nearer point.
    while (pending > 0 && distanceSquaredTo(nodes_[stack[pending - 1]].box, query) >= best) --pending;
    if (pending == 0) break;
    node = stack[--pending];
  }
  return found ? std::sqrt(best) : -1.0f;
}

}  // namespace drape
