#include "contacts.h"

#include <algorithm>
#include <cmath>

namespace drape {
namespace {

// Barycentric slack when deciding that a sphere's centre lies over a triangle's face: shared edges
// and vertices then belong to every triangle around them, so a sphere crossing the cloth exactly at
// an edge or a vertex is still seen as crossing a face.
constexpr float kFaceSlack = 0.02f;

bool overlaps(const Aabb& a, const Aabb& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
         a.min.z <= b.max.z && b.min.z <= a.max.z;
}

Vec3 extent(const Aabb& box) { return box.max - box.min; }
float largestSide(const Aabb& box) {
  const Vec3 e = extent(box);
  return std::max({e.x, e.y, e.z});
}

Vec3 particlePosition(const ParticleArrays& p, std::uint32_t k) { return {p.x[k], p.y[k], p.z[k]}; }
Vec3 particlePreviousPosition(const ParticleArrays& p, std::uint32_t k) {
  return {p.previousX[k], p.previousY[k], p.previousZ[k]};
}

Aabb sweptSphereBox(const SpherePool& spheres, std::uint32_t k, float margin) {
  const Vec3 now = spheres.position(k);
  const Vec3 before = spheres.previousPosition(k);
  const float reach = spheres.radius[k] + margin;
  return {{std::min(now.x, before.x) - reach, std::min(now.y, before.y) - reach, std::min(now.z, before.z) - reach},
          {std::max(now.x, before.x) + reach, std::max(now.y, before.y) + reach, std::max(now.z, before.z) + reach}};
}

Aabb triangleBox(const ParticleArrays& p, const std::uint32_t* corners) {
  Aabb box{particlePosition(p, corners[0]), particlePosition(p, corners[0])};
  for (int c = 0; c < 3; ++c) {
    for (Vec3 v : {particlePosition(p, corners[c]), particlePreviousPosition(p, corners[c])}) {
      box.min = {std::min(box.min.x, v.x), std::min(box.min.y, v.y), std::min(box.min.z, v.z)};
      box.max = {std::max(box.max.x, v.x), std::max(box.max.y, v.y), std::max(box.max.z, v.z)};
    }
  }
  return box;
}

// The side of the triangle's plane the sphere centre was on at the start of the substep. A centre
// exactly on the plane takes the side it is moving away from.
float startingSide(const ParticleArrays& p, const std::uint32_t* corners, Vec3 centreBefore, Vec3 centreNow) {
  const Vec3 a = particlePreviousPosition(p, corners[0]);
  const Vec3 normal = cross(particlePreviousPosition(p, corners[1]) - a, particlePreviousPosition(p, corners[2]) - a);
  const float height = dot(centreBefore - a, normal);
  if (height != 0.0f) return height > 0.0f ? 1.0f : -1.0f;
  return dot(centreNow - centreBefore, normal) > 0.0f ? -1.0f : 1.0f;
}

void gatherSpherePairs(BroadPhase& broadPhase, ContactSet& contacts) {
  for (std::uint32_t a : broadPhase.live()) {
    const Aabb& box = broadPhase.sphereBoxes[a];
    broadPhase.grid.forEachCandidate(box, [&](std::uint32_t b) {
      if (b <= a || !overlaps(box, broadPhase.sphereBoxes[b])) return;
      if (contacts.pairCount == contacts.pairs.size()) {
        contacts.overflowed = true;
        return;
      }
      contacts.pairs[contacts.pairCount++] = {a, b};
    });
  }
}

void gatherPatchContacts(const Cloth& cloth, std::uint32_t clothIndex, std::size_t patchIndex,
                         const SpherePool& spheres, BroadPhase& broadPhase, ContactSet& contacts) {
  const ClothTopology& topology = *cloth.topology;
  const ClothPatch& patch = topology.patches[patchIndex];
  const Aabb& patchBox = cloth.patchBounds[patchIndex];
  const int cellsU = topology.resolutionU - 1;
  broadPhase.grid.forEachCandidate(patchBox, [&](std::uint32_t sphere) {
    const Aabb& sphereBox = broadPhase.sphereBoxes[sphere];
    if (!overlaps(patchBox, sphereBox)) return;
    for (int v = patch.cellV0; v < patch.cellV1; ++v) {
      for (int u = patch.cellU0; u < patch.cellU1; ++u) {
        for (int half = 0; half < 2; ++half) {
          const auto triangle = static_cast<std::uint32_t>(2 * (v * cellsU + u) + half);
          const std::uint32_t* corners = &topology.triangles[3 * static_cast<std::size_t>(triangle)];
          if (!overlaps(triangleBox(cloth.particles, corners), sphereBox)) continue;
          if (contacts.clothContactCount == contacts.clothContacts.size()) {
            contacts.overflowed = true;
            return;
          }
          const float side =
              startingSide(cloth.particles, corners, spheres.previousPosition(sphere), spheres.position(sphere));
          contacts.clothContacts[contacts.clothContactCount++] = {sphere, clothIndex, triangle, side};
        }
      }
    }
  });
}

bool touchesAnySphere(const Cloth& cloth, const BroadPhase& broadPhase) {
  for (std::uint32_t sphere : broadPhase.live()) {
    if (overlaps(cloth.bounds, broadPhase.sphereBoxes[sphere])) return true;
  }
  return false;
}

// Moves a body that the ground pushed up by `depth` back towards where it was, in the ground's
// plane, by at most friction * depth (position-based Coulomb friction, Mueller et al. 2014).
void applyGroundFriction(float& x, float& z, float previousX, float previousZ, float depth, float friction) {
  const float slideX = x - previousX;
  const float slideZ = z - previousZ;
  const float slide = std::sqrt(slideX * slideX + slideZ * slideZ);
  if (slide <= 0.0f) return;
  const float removed = std::min(1.0f, friction * depth / slide);
  x -= slideX * removed;
  z -= slideZ * removed;
}

struct ClosestPoint {
  float weights[3];  // barycentric weights of the point on the triangle
  Vec3 point;
};

ClosestPoint closestOnSegment(Vec3 p, Vec3 q, Vec3 x, int first, int second) {
  const Vec3 pq = q - p;
  const float lengthSq = lengthSquared(pq);
  const float t = lengthSq > 0.0f ? std::clamp(dot(x - p, pq) / lengthSq, 0.0f, 1.0f) : 0.0f;
  ClosestPoint result{{0.0f, 0.0f, 0.0f}, p + pq * t};
  result.weights[first] = 1.0f - t;
  result.weights[second] = t;
  return result;
}

ClosestPoint closestOnBoundary(Vec3 a, Vec3 b, Vec3 c, Vec3 x) {
  const ClosestPoint candidates[3] = {closestOnSegment(a, b, x, 0, 1), closestOnSegment(b, c, x, 1, 2),
                                      closestOnSegment(c, a, x, 2, 0)};
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (lengthSquared(x - candidates[k].point) < lengthSquared(x - candidates[best].point)) best = k;
  }
  return candidates[best];
}

struct Barycentric {
  float a, b, c;
  bool isOverFace() const { return a >= -kFaceSlack && b >= -kFaceSlack && c >= -kFaceSlack; }
};

// Barycentric weights of the projection of p onto the plane of triangle (a, a + e1, a + e2);
// areaSq = |e1 x e2|^2.
Barycentric barycentric(Vec3 p, Vec3 a, Vec3 e1, Vec3 e2, float areaSq) {
  const Vec3 ap = p - a;
  const float d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2);
  const float d20 = dot(ap, e1), d21 = dot(ap, e2);
  const float wb = (d11 * d20 - d01 * d21) / areaSq;
  const float wc = (d00 * d21 - d01 * d20) / areaSq;
  return {1.0f - wb - wc, wb, wc};
}

// Weights clamped into the triangle, for sharing a correction between its corners.
void faceWeights(Barycentric w, float* weights) {
  const float b = std::clamp(w.b, 0.0f, 1.0f), c = std::clamp(w.c, 0.0f, 1.0f);
  const float sum = std::max(1.0f, b + c);
  weights[1] = b / sum;
  weights[2] = c / sum;
  weights[0] = 1.0f - weights[1] - weights[2];
}

struct TriangleContact {
  float weights[3];  // barycentric weights of the touching point
  Vec3 normal;       // unit, from the triangle towards the sphere
  float depth = 0.0f;
};

// A triangle now and at the start of the substep.
struct MovingTriangle {
  Vec3 a, b, c;
  Vec3 aBefore, bBefore, cBefore;
};

// Where, in barycentric weights, the sphere centre met the triangle's plane this substep, judged in
// the triangle's own moving frame: the relative path from (centre before, triangle before) to (centre
// now, triangle now) crosses the plane at t = heightBefore / (heightBefore - height). Seen this way a
// cloth sweeping back past a sphere (a snapping tent) is caught just like a sphere passing a still
// cloth; the orthogonal projection alone is no guide, since deep behind a tented cloth it lands beside
// every face.
Barycentric crossingPoint(const MovingTriangle& t, Vec3 centreBefore, float side, float height, Barycentric now) {
  const Vec3 e1 = t.bBefore - t.aBefore;
  const Vec3 e2 = t.cBefore - t.aBefore;
  const Vec3 n = cross(e1, e2);
  const float areaSq = lengthSquared(n);
  if (areaSq <= 1e-20f) return now;
  const float heightBefore = dot(centreBefore - t.aBefore, n) * (side / std::sqrt(areaSq));
  if (heightBefore <= 0.0f) return now;  // started on the plane: judge where it is now
  const Barycentric before = barycentric(centreBefore, t.aBefore, e1, e2, areaSq);
  const float f = heightBefore / (heightBefore - height);
  return {before.a + (now.a - before.a) * f, before.b + (now.b - before.b) * f, before.c + (now.c - before.c) * f};
}

// Finds how a sphere centre touches a triangle, if it does, pushing it to the allowed `side`.
bool findTriangleContact(const MovingTriangle& t, Vec3 centre, Vec3 centreBefore, float side, float reach,
                         TriangleContact& contact) {
  const Vec3 e1 = t.b - t.a;
  const Vec3 e2 = t.c - t.a;
  const Vec3 n = cross(e1, e2);
  const float areaSq = lengthSquared(n);
  if (areaSq <= 1e-20f) return false;  // a collapsed triangle has no plane
  const Vec3 faceNormal = n * (side / std::sqrt(areaSq));
  const float height = dot(centre - t.a, faceNormal);
  if (height >= reach) return false;

  const Barycentric now = barycentric(centre, t.a, e1, e2, areaSq);
  if (height <= 0.0f) {
    // Past the plane: caught if its path crossed the plane within half of `reach` outside the
    // triangle, so that no gap opens between neighbouring triangles however the crossing point is
    // rounded. (A full `reach` claims crossings that belong to neighbours tilted by the sphere, and
    // their face normals then fling the light particles.) A barycentric weight of -x lies x times the
    // corner's altitude (|n| / opposite edge) outside the edge.
    const Barycentric w = crossingPoint(t, centreBefore, side, height, now);
    const float scale = 0.5f * reach / std::sqrt(areaSq);
    if (w.a < -scale * length(t.c - t.b) || w.b < -scale * length(t.a - t.c) || w.c < -scale * length(e1)) {
      return false;  // crossed the plane beside this triangle: a neighbour's business, or none's
    }
    faceWeights(w, contact.weights);
    contact.normal = faceNormal;
    contact.depth = reach - height;
    return true;
  }
  if (now.isOverFace()) {
    faceWeights(now, contact.weights);
    contact.normal = faceNormal;
    contact.depth = reach - height;
    return true;
  }
  // Beside the face, on the allowed side: an edge or a vertex may touch.
  const ClosestPoint closest = closestOnBoundary(t.a, t.b, t.c, centre);
  const Vec3 offset = centre - closest.point;
  const float distance = length(offset);
  if (distance >= reach || distance <= 0.0f) return false;
  const Vec3 normal = offset / distance;
  // Near the plane the closest boundary point pulls sideways, along the cloth: a sphere sunk that
  // deep is the business of the faces under it, and sideways pushes would tear the grid apart. Edges
  // and corners push only within 60 degrees of the face normal, which still covers folds and ridges.
  if (dot(normal, faceNormal) < 0.5f) return false;
  std::copy(std::begin(closest.weights), std::end(closest.weights), contact.weights);
  contact.normal = normal;
  contact.depth = reach - distance;
  return true;
}

// Moves a sphere and one cloth particle apart along `normal` by `depth`, shared by inverse mass
// (weights: the particle's barycentric share of a touching point).
void shareCorrection(SpherePool& spheres, std::uint32_t s, ParticleArrays& p, const std::uint32_t* corners,
                     const float* weights, Vec3 normal, float depth) {
  const float ws = spheres.inverseMass[s];
  float generalisedInverseMass = ws;
  for (int k = 0; k < 3; ++k) generalisedInverseMass += weights[k] * weights[k] * p.inverseMass[corners[k]];
  if (generalisedInverseMass <= 0.0f) return;
  const float lambda = depth / generalisedInverseMass;
  spheres.x[s] += ws * lambda * normal.x;
  spheres.y[s] += ws * lambda * normal.y;
  spheres.z[s] += ws * lambda * normal.z;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = corners[k];
    const float move = weights[k] * p.inverseMass[v] * lambda;
    p.x[v] -= move * normal.x;
    p.y[v] -= move * normal.y;
    p.z[v] -= move * normal.z;
  }
}

// One sphere against one triangle. Returns the depth removed relative to the contact distance.
float projectSphereTriangle(Cloth& cloth, SpherePool& spheres, const SphereClothContact& contact) {
  ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(contact.triangle)];
  const std::uint32_t s = contact.sphere;
  const float reach = spheres.radius[s] + cloth.thickness;
  const MovingTriangle triangle{particlePosition(p, corners[0]),         particlePosition(p, corners[1]),
                                particlePosition(p, corners[2]),         particlePreviousPosition(p, corners[0]),
                                particlePreviousPosition(p, corners[1]), particlePreviousPosition(p, corners[2])};
  const Vec3 centre = spheres.position(s);
  TriangleContact touch;
  const Vec3 centreBefore = spheres.previousPosition(s);
  if (!findTriangleContact(triangle, centre, centreBefore, contact.side, reach, touch)) return 0.0f;
  // No contact can be deeper than the contact distance plus how far sphere and triangle moved
  // towards each other this substep; a deeper one comes from a triangle that earlier corrections of
  // this sweep tilted, and following it fully would fling the light particles.
  const float travel = length(centre - centreBefore) +
                       std::max({length(triangle.a - triangle.aBefore), length(triangle.b - triangle.bBefore),
                                 length(triangle.c - triangle.cBefore)});
  touch.depth = std::min(touch.depth, reach + travel);
  shareCorrection(spheres, s, p, corners, touch.weights, touch.normal, touch.depth);
  return touch.depth / reach;
}

}  // namespace

void gatherContacts(std::span<Cloth> cloths, const SpherePool& spheres, BroadPhase& broadPhase,
                    ContactSet& contacts) {
  contacts.pairCount = 0;
  contacts.clothContactCount = 0;
  contacts.overflowed = false;
  broadPhase.liveCount = 0;
  broadPhase.maxSphereTravel = 0.0f;

  float thickest = 0.0f;
  for (const Cloth& cloth : cloths) thickest = std::max(thickest, cloth.thickness);
  float cellSize = 0.0f;
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] == 0) continue;
    // The margin catches what relaxation moves into reach after gathering.
    const float margin = 0.25f * spheres.radius[k] + thickest + 0.005f;
    broadPhase.sphereBoxes[k] = sweptSphereBox(spheres, k, margin);
    broadPhase.liveSpheres[broadPhase.liveCount++] = k;
    broadPhase.maxSphereTravel =
        std::max(broadPhase.maxSphereTravel, length(spheres.position(k) - spheres.previousPosition(k)));
    cellSize = std::max(cellSize, largestSide(broadPhase.sphereBoxes[k]));
  }
  if (broadPhase.liveCount == 0) return;

  for (const Cloth& cloth : cloths) {
    if (!touchesAnySphere(cloth, broadPhase)) continue;
    for (const Aabb& box : cloth.patchBounds) cellSize = std::max(cellSize, largestSide(box));
  }
  // A little larger than every box, so that rounding cannot make a box span three cells.
  broadPhase.grid.build(broadPhase.live(), broadPhase.sphereBoxes.data(), cellSize * 1.01f + 1e-4f);

  gatherSpherePairs(broadPhase, contacts);
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!touchesAnySphere(cloths[c], broadPhase)) continue;
    for (std::size_t patch = 0; patch < cloths[c].patchBounds.size(); ++patch) {
      gatherPatchContacts(cloths[c], c, patch, spheres, broadPhase, contacts);
    }
  }
}

bool isNearGround(const Cloth& cloth, const GroundDef& ground, float maxSphereTravel) {
  // Relaxation moves a particle by at most what pushes it: its links (bounded by the cloth's own
  // motion, inside the bounds) and spheres (bounded by their travel). 0.1 m covers the rest.
  return cloth.bounds.min.y <= ground.height + cloth.thickness + maxSphereTravel + 0.1f;
}

void solveGroundForCloth(Cloth& cloth, const GroundDef& ground) {
  ParticleArrays& p = cloth.particles;
  const float floor = ground.height + cloth.thickness;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.y[k] >= floor || p.inverseMass[k] == 0.0f) continue;
    const float depth = floor - p.y[k];
    p.y[k] = floor;
    applyGroundFriction(p.x[k], p.z[k], p.previousX[k], p.previousZ[k], depth, ground.friction);
  }
}

void solveGroundForSpheres(SpherePool& spheres, std::span<const std::uint32_t> live, const GroundDef& ground) {
  for (std::uint32_t k : live) {
    const float floor = ground.height + spheres.radius[k];
    if (spheres.y[k] >= floor) continue;
    const float depth = floor - spheres.y[k];
    spheres.y[k] = floor;
    applyGroundFriction(spheres.x[k], spheres.z[k], spheres.previousX[k], spheres.previousZ[k], depth,
                        ground.friction);
  }
}

float solveSpherePairs(SpherePool& spheres, const ContactSet& contacts) {
  float deepest = 0.0f;
  for (std::uint32_t k = 0; k < contacts.pairCount; ++k) {
    const auto [a, b] = contacts.pairs[k];
    const Vec3 offset = spheres.position(b) - spheres.position(a);
    const float distanceSq = lengthSquared(offset);
    const float reach = spheres.radius[a] + spheres.radius[b];
    if (distanceSq >= reach * reach) continue;
    const float distance = std::sqrt(distanceSq);
    // Coincident centres have no direction; separate them vertically.
    const Vec3 normal = distance > 0.0f ? offset / distance : Vec3{0.0f, 1.0f, 0.0f};
    const float wa = spheres.inverseMass[a];
    const float wb = spheres.inverseMass[b];
    const float lambda = (reach - distance) / (wa + wb);
    deepest = std::max(deepest, (reach - distance) / reach);
    spheres.x[a] -= wa * lambda * normal.x;
    spheres.y[a] -= wa * lambda * normal.y;
    spheres.z[a] -= wa * lambda * normal.z;
    spheres.x[b] += wb * lambda * normal.x;
    spheres.y[b] += wb * lambda * normal.y;
    spheres.z[b] += wb * lambda * normal.z;
  }
  return deepest;
}

float solveSphereCloth(std::span<Cloth> cloths, SpherePool& spheres, const ContactSet& contacts) {
  float deepest = 0.0f;
  for (std::uint32_t k = 0; k < contacts.clothContactCount; ++k) {
    const SphereClothContact& contact = contacts.clothContacts[k];
    deepest = std::max(deepest, projectSphereTriangle(cloths[contact.cloth], spheres, contact));
  }
  return deepest;
}

}  // namespace drape
