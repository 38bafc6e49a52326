#pragma once
// A bounding volume hierarchy over a fixed set of triangles, for nearest-point queries: the
// triangle mesh collider's broad phase. Built once (median splits along the longest axis of the
// centres, 4 triangles a leaf); a query walks it nearest box first and allocates nothing.

#include <cstdint>
#include <span>
#include <vector>

#include "drape/math.h"

namespace drape {

class TriangleBvh {
 public:
  // triangles: three vertex indices each, all below vertices.size().
  TriangleBvh(std::span<const Vec3> vertices, std::span<const std::uint32_t> triangles);

  // The box of every triangle.
  Aabb bounds() const { return nodes_.empty() ? Aabb{} : nodes_[0].box; }
  // The point of the triangles nearest to query, if one is closer than reach: the point and the
  // triangle's unit normal (by its winding), in point and faceNormal; its distance is returned.
  // Returns a negative number when no triangle is that close.
  float nearest(Vec3 query, float reach, Vec3& point, Vec3& faceNormal) const;

 private:
  struct Node {
    Aabb box;
    std::uint32_t first = 0;  // leaf: first triangle; inner: the second child (the first follows this node)
    std::uint32_t count = 0;  // triangles of a leaf; 0 for an inner node
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::vector<Vec3>& centres, int depth);

  std::vector<Node> nodes_;
  std::vector<Vec3> corners_;  // three per triangle, in the order of the leaves
};

}  // namespace drape
