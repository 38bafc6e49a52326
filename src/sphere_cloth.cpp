#include "sphere_cloth.h"

#include <algorithm>
#include <cmath>

#include "colliders/collider_contact.h"
#include "self_collision.h"

namespace drape {
namespace {

Vec3 previousPosition(const ParticleArrays& p, std::uint32_t k) {
  return {p.previousX[k], p.previousY[k], p.previousZ[k]};
}

// The point a fraction t of the way from `from` to `to`, the corners `first` and `second` of a triangle.
ClosestPoint onEdge(Vec3 from, Vec3 to, float t, int first, int second) {
  ClosestPoint result{from + (to - from) * t, {0.0f, 0.0f, 0.0f}};
  result.weights[first] = 1.0f - t;
  result.weights[second] = t;
  return result;
}

ClosestPoint closestOnSegment(Vec3 p, Vec3 q, Vec3 x, int first, int second) {
  const float lengthSq = lengthSquared(q - p);
  return onEdge(p, q, lengthSq > 0.0f ? std::clamp(dot(x - p, q - p) / lengthSq, 0.0f, 1.0f) : 0.0f, first, second);
}

// The closest of the three edges' closest points: what a collapsed triangle has.
ClosestPoint closestOnEdges(Vec3 a, Vec3 b, Vec3 c, Vec3 x) {
  ClosestPoint best = closestOnSegment(a, b, x, 0, 1);
  for (const ClosestPoint& other : {closestOnSegment(b, c, x, 1, 2), closestOnSegment(c, a, x, 2, 0)}) {
    if (lengthSquared(x - other.point) < lengthSquared(x - best.point)) best = other;
  }
  return best;
}

}  // namespace

ClosestPoint closestOnTriangle(Vec3 a, Vec3 b, Vec3 c, Vec3 x) {
  const Vec3 ab = b - a, ac = c - a;
  // Collapsed to a segment or a point: the regions below would divide by a zero length.
  if (lengthSquared(cross(ab, ac)) <= 0.0f) return closestOnEdges(a, b, c, x);
  const Vec3 fromA = x - a;
  const float abA = dot(ab, fromA), acA = dot(ac, fromA);
  if (abA <= 0.0f && acA <= 0.0f) return {a, {1.0f, 0.0f, 0.0f}};
  const Vec3 fromB = x - b;
  const float abB = dot(ab, fromB), acB = dot(ac, fromB);
  if (abB >= 0.0f && acB <= abB) return {b, {0.0f, 1.0f, 0.0f}};
  const float areaC = abA * acB - abB * acA;  // c's weight of x's projection, times |ab x ac|^2
  if (areaC <= 0.0f && abA >= 0.0f && abB <= 0.0f) return onEdge(a, b, abA / (abA - abB), 0, 1);
  const Vec3 fromC = x - c;
  const float abC = dot(ab, fromC), acC = dot(ac, fromC);
  if (acC >= 0.0f && abC <= acC) return {c, {0.0f, 0.0f, 1.0f}};
  const float areaB = abC * acA - abA * acC;  // likewise for b
  if (areaB <= 0.0f && acA >= 0.0f && acC <= 0.0f) return onEdge(a, c, acA / (acA - acC), 0, 2);
  const float areaA = abB * acC - abC * acB;  // likewise for a
  if (areaA <= 0.0f && acB - abB >= 0.0f && abC - acC >= 0.0f) {
    return onEdge(b, c, (acB - abB) / ((acB - abB) + (abC - acC)), 1, 2);
  }
  const float area = areaA + areaB + areaC;
  if (!(area > 0.0f)) return closestOnEdges(a, b, c, x);  // so thin that rounding lost its area
  const float wb = areaB / area, wc = areaC / area;
  return {a + ab * wb + ac * wc, {1.0f - wb - wc, wb, wc}};
}

SphereClothContact makeSphereClothContact(const Cloth& cloth, std::uint32_t clothIndex, std::uint32_t triangle,
                                          const SpherePool& spheres, std::uint32_t sphere) {
  const ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(triangle)];
  const Vec3 a = previousPosition(p, corners[0]);
  const Vec3 b = previousPosition(p, corners[1]);
  const Vec3 c = previousPosition(p, corners[2]);
  const Vec3 centre = spheres.previousPosition(sphere);
  const ClosestPoint closest = closestOnTriangle(a, b, c, centre);

  SphereClothContact contact{sphere, clothIndex, triangle, {}, {}};
  std::copy(std::begin(closest.weights), std::end(closest.weights), contact.weights);
  const Vec3 offset = centre - closest.point;
  const float distance = length(offset);
  if (distance > 1e-6f) {
    contact.normal = offset / distance;
  } else {
    // The centre lies on the triangle: push it back against the way it is going.
    const Vec3 face = normalize(cross(b - a, c - a));
    const Vec3 motion = spheres.position(sphere) - centre;
    contact.normal = dot(motion, face) > 0.0f ? -face : face;
    if (lengthSquared(contact.normal) == 0.0f) contact.normal = {0.0f, 1.0f, 0.0f};  // a collapsed triangle
  }
  return contact;
}

namespace {

// The point that the contact's weights pick on the triangle, as it is now.
Vec3 contactPoint(const Cloth& cloth, const SphereClothContact& contact) {
  const ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(contact.triangle)];
  const float* w = contact.weights;
  return Vec3{p.x[corners[0]], p.y[corners[0]], p.z[corners[0]]} * w[0] +
         Vec3{p.x[corners[1]], p.y[corners[1]], p.z[corners[1]]} * w[1] +
         Vec3{p.x[corners[2]], p.y[corners[2]], p.z[corners[2]]} * w[2];
}

// How far that point moved since the start of the substep.
Vec3 contactPointMotion(const Cloth& cloth, const SphereClothContact& contact) {
  const ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(contact.triangle)];
  Vec3 motion{};
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = corners[k];
    motion += Vec3{p.x[v] - p.previousX[v], p.y[v] - p.previousY[v], p.z[v] - p.previousZ[v]} * contact.weights[k];
  }
  return motion;
}

// Position-based Coulomb friction (Mueller et al. 2014): of the sphere's slide over the substep
// relative to the cloth under it (`relative`, across the unit normal n), removes all of it if it is
// at most staticFriction x the normal push (the sphere sticks), else at most friction x the push.
// Returns the change of the relative motion.
Vec3 frictionMove(Vec3 relative, Vec3 n, float pushed, float friction, float staticFriction) {
  if (pushed <= 0.0f) return {};
  const Vec3 slide = relative - n * dot(relative, n);
  const float sliding = length(slide);
  if (sliding <= 0.0f) return {};
  if (sliding <= staticFriction * pushed) return slide * -1.0f;
  if (friction <= 0.0f) return {};
  return slide * -std::min(1.0f, friction * pushed / sliding);
}

}  // namespace

float sphereClothDepth(const Cloth& cloth, const SpherePool& spheres, const SphereClothContact& contact) {
  const float reach = spheres.radius[contact.sphere] + cloth.thickness;
  return reach - dot(spheres.position(contact.sphere) - contactPoint(cloth, contact), contact.normal);
}

namespace {

// Whether the contact's plane may be re-taken where the sphere is now (retakenDepth): it is on the
// side of the triangle's plane it started on (not through the cloth beside it), and it slid along the
// triangle rather than hit it: relative to the triangle it moved by at most a quarter of its reach
// across the triangle's plane in the substep, however far along it. (Measured along the contact's
// own normal, which tilts back for a triangle ahead, a ball sliding at 5 m/s counted as a hit and was
// braked to 53 % of Coulomb's distance, and with the motion bounded by the reach too, one at 10 m/s.)
// The face is (b - a) x (c - a) unnormalised: |dot(relative, face)| <= reach / 4 |face|.
bool slidesOver(const Cloth& cloth, const SpherePool& spheres, const SphereClothContact& contact, float reach) {
  const ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(contact.triangle)];
  const Vec3 centre = spheres.position(contact.sphere), startCentre = spheres.previousPosition(contact.sphere);
  const Vec3 a = positionOf(p, corners[0]), b = positionOf(p, corners[1]), c = positionOf(p, corners[2]);
  const Vec3 a0 = previousPosition(p, corners[0]), b0 = previousPosition(p, corners[1]),
             c0 = previousPosition(p, corners[2]);
  const Vec3 face = cross(b - a, c - a);
  const float sideBefore = dot(startCentre - a0, cross(b0 - a0, c0 - a0));
  const float sideNow = dot(centre - a, face);
  if (!((sideBefore > 0.0f && sideNow > 0.0f) || (sideBefore < 0.0f && sideNow < 0.0f))) return false;
  const Vec3 relative = centre - startCentre - contactPointMotion(cloth, contact);
  const float across = dot(relative, face);
  return across * across <= 0.0625f * reach * reach * lengthSquared(face);  // (reach / 4)^2
}
}  // namespace

float retakenDepth(const Cloth& cloth, const SpherePool& spheres, SphereClothContact& contact) {
  const Vec3 centre = spheres.position(contact.sphere);
  const float reach = spheres.radius[contact.sphere] + cloth.thickness;
  const float height = dot(centre - contactPoint(cloth, contact), contact.normal);
  // Clear of the plane: the triangle lay behind it when it was taken, and a new plane would push no
  // more. Behind it: the sphere went through the cloth, and only this plane knows the side it came from.
  if (height >= reach || !(height > 0.0f) || !slidesOver(cloth, spheres, contact, reach)) return reach - height;
  const ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(contact.triangle)];
  const ClosestPoint closest =
      closestOnTriangle(positionOf(p, corners[0]), positionOf(p, corners[1]), positionOf(p, corners[2]), centre);
  const Vec3 offset = centre - closest.point;
  const float distance = length(offset);
  if (!(distance > 1e-6f) || !(dot(offset, contact.normal) > 0.0f)) return reach - height;  // facing away
  std::copy(std::begin(closest.weights), std::end(closest.weights), contact.weights);
  contact.normal = offset / distance;
  return reach - distance;
}

float projectSphereClothContact(Cloth& cloth, const SpherePool& spheres, const SphereClothContact& contact,
                                float sphereInverseMass, Vec3& sphereMove) {
  ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = &cloth.topology->triangles[3 * static_cast<std::size_t>(contact.triangle)];
  const Vec3 n = contact.normal;
  const float* w = contact.weights;
  const float reach = spheres.radius[contact.sphere] + cloth.thickness;
  const float depth = sphereClothDepth(cloth, spheres, contact);
  if (depth <= 0.0f) return 0.0f;

  // Each corner's inverse mass in this projection: its own, or 0 where a collider holds it. A corner
  // the push would take behind the ground or another collider's plane rests on it, which pushes back
  // (Guendelman et al. 2003 freeze what supports a stack in the same way): without that a heavy
  // sphere drives the light particles under it into the ground every sweep.
  // So is a corner that lies on layers of cloth on a collider and is pushed towards them (restsOnStack).
  float cornerInverseMass[3];
  for (int k = 0; k < 3; ++k)
    cornerInverseMass[k] = restsOnStack(cloth, corners[k], n) ? 0.0f : p.inverseMass[corners[k]];
  float lambda = 0.0f;
  for (int pass = 0; pass < 4; ++pass) {  // each pass grounds a corner more, or is the last
    float generalisedInverseMass = sphereInverseMass;
    for (int k = 0; k < 3; ++k) generalisedInverseMass += w[k] * w[k] * cornerInverseMass[k];
    if (generalisedInverseMass <= 0.0f) return 0.0f;
    lambda = depth / generalisedInverseMass;
    bool grounded = false;
    for (int k = 0; k < 3; ++k) {
      const float share = w[k] * cornerInverseMass[k] * lambda;
      if (share <= 0.0f) continue;
      const std::uint32_t v = corners[k];
      const Vec3 to{p.x[v] - share * n.x, p.y[v] - share * n.y, p.z[v] - share * n.z};
      if (isHeldByColliders(cloth.colliderContacts, v, to)) {
        cornerInverseMass[k] = 0.0f;
        grounded = true;
      }
    }
    if (!grounded) break;
  }
  sphereMove += n * (sphereInverseMass * lambda);
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = corners[k];
    const float move = w[k] * cornerInverseMass[k] * lambda;
    p.x[v] -= move * n.x;
    p.y[v] -= move * n.y;
    p.z[v] -= move * n.z;
  }
  return depth / reach;
}

namespace {

// The shortest move d of the sphere with n_i . d >= depth_i for every contact i of `contacts`
// (depth[i] < 0: a contact that asks nothing). Hildreth's dual coordinate ascent: d = sum lambda_i
// n_i with lambda_i >= 0, raising or lowering one multiplier at a time. Unlike pushing out of one
// contact after another, its limit does not depend on their order, so a sphere in a dimple of tilted
// triangles is pushed straight out of it and not along whichever triangle came first.
Vec3 shortestPushOut(const SphereClothContact* all, std::span<const std::uint32_t> contacts, const float* depth,
                     float* multipliers, float radius) {
  constexpr int kMaxPasses = 32;
  std::fill(multipliers, multipliers + contacts.size(), 0.0f);
  Vec3 move{};
  const float settled = 1e-6f * radius;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    float largestChange = 0.0f;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const Vec3 n = all[contacts[i]].normal;
      const float raised = std::max(0.0f, multipliers[i] + depth[i] - dot(n, move));
      const float change = raised - multipliers[i];
      multipliers[i] = raised;
      move += n * change;
      largestChange = std::max(largestChange, std::abs(change));
    }
    if (largestChange <= settled) break;
  }
  return move;
}

// The depth of each contact with a cloth that is (held = true) or is not held by pins, -1 for the
// others; returns the deepest, relative to radius + thickness.
float depthsOf(std::span<const Cloth> cloths, const SpherePool& spheres, SphereClothContact* all,
               std::span<const std::uint32_t> contacts, bool held, float* depth) {
  float deepest = 0.0f;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    SphereClothContact& contact = all[contacts[i]];
    const Cloth& cloth = cloths[contact.cloth];
    depth[i] = cloth.isHeld() == held ? retakenDepth(cloth, spheres, contact) : -1.0f;
    deepest = std::max(deepest, depth[i] / (spheres.radius[contact.sphere] + cloth.thickness));
  }
  return deepest;
}

// The corners of the contacts with free cloth (only those with depth[i] > 0 when depth is given),
// each once, as sorted keys cloth << 32 | particle: so the corners of one cloth are consecutive.
std::size_t gatherFreePatch(std::span<const Cloth> cloths, const SphereClothContact* all,
                            std::span<const std::uint32_t> contacts, const float* depth, std::uint64_t* patch) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const SphereClothContact& contact = all[contacts[i]];
    if (cloths[contact.cloth].isHeld() || (depth != nullptr && depth[i] <= 0.0f)) continue;
    const std::uint32_t* corners = &cloths[contact.cloth].topology->triangles[3 * std::size_t{contact.triangle}];
    for (int k = 0; k < 3; ++k) patch[count++] = (std::uint64_t{contact.cloth} << 32) | corners[k];
  }
  std::sort(patch, patch + count);
  return static_cast<std::size_t>(std::unique(patch, patch + count) - patch);
}

}  // namespace

float pushSphereOutOfHeldCloth(std::span<const Cloth> cloths, SpherePool& spheres, std::uint32_t sphere,
                               SphereClothContact* all, std::span<const std::uint32_t> contacts, PushScratch scratch,
                               Vec3 predicted) {
  float* depth = scratch.floats + contacts.size();
  const float deepest = depthsOf(cloths, spheres, all, contacts, true, depth);
  if (deepest <= 0.0f) return 0.0f;
  float* multipliers = scratch.floats;
  Vec3 move = shortestPushOut(all, contacts, depth, multipliers, spheres.radius[sphere]);
  // The cloth under the sphere: its motion and friction, averaged with the weights of the pushes.
  Vec3 clothMotion{};
  float friction = 0.0f, staticFriction = 0.0f, total = 0.0f;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (multipliers[i] <= 0.0f) continue;
    const SphereClothContact& contact = all[contacts[i]];
    const Cloth& cloth = cloths[contact.cloth];
    clothMotion += contactPointMotion(cloth, contact) * multipliers[i];
    friction += cloth.friction * multipliers[i];
    staticFriction += cloth.staticFriction * multipliers[i];
    total += multipliers[i];
  }
  const float pushed = length(move);
  if (total > 0.0f && pushed > 0.0f) {
    // Coulomb's bound is the normal push of the whole substep, from where integration put the
    // sphere: the sweeps before this one pushed it too, and this one's alone is whatever they left
    // (bounded by this sweep's push alone, the light balls of tests/taut_net_test.cpp slid up to 2.2
    // times as far as Coulomb says).
    const Vec3 n = move / pushed;
    const Vec3 position = spheres.position(sphere) + move;
    const float normal = std::max(pushed, dot(position - predicted, n));
    const Vec3 sphereMotion = position - spheres.previousPosition(sphere);
    move += frictionMove(sphereMotion - clothMotion / total, n, normal, friction / total, staticFriction / total);
  }
  spheres.moveBy(sphere, move);
  return deepest;
}

float pushSphereAndFreeClothApart(std::span<Cloth> cloths, SpherePool& spheres, std::uint32_t sphere,
                                  SphereClothContact* all, std::span<const std::uint32_t> contacts, PushScratch scratch,
                                  Vec3 predicted) {
  float* depth = scratch.floats + contacts.size();
  const float deepest = depthsOf(cloths, spheres, all, contacts, false, depth);
  // The closest contact: a sphere the sweeps before this one already pushed clear still rests on the
  // cloth, and friction still acts (within a hundredth of its reach).
  std::size_t closest = 0;
  for (std::size_t i = 1; i < contacts.size(); ++i) {
    if (depth[i] > depth[closest]) closest = i;
  }
  if (contacts.empty()) return 0.0f;
  const float reach = spheres.radius[sphere] + cloths[all[contacts[closest]].cloth].thickness;
  if (depth[closest] < -0.01f * reach) return 0.0f;
  const Vec3 move =
      deepest > 0.0f ? shortestPushOut(all, contacts, depth, scratch.floats, spheres.radius[sphere]) : Vec3{};

  // The patch: every corner of the triangles the sphere meets (pushSphereOutOfHeldCloth takes held cloth).
  std::uint64_t* patch = scratch.corners;
  const std::size_t count = gatherFreePatch(cloths, all, contacts, nullptr, patch);
  const auto clothOf = [&](std::uint64_t key) -> Cloth& { return cloths[key >> 32]; };
  const auto particlesOf = [&](std::uint64_t key) -> ParticleArrays& { return clothOf(key).particles; };
  const auto indexOf = [](std::uint64_t key) { return static_cast<std::uint32_t>(key); };

  // Sphere and patch move apart by `move` in inverse proportion to their masses: momentum is kept.
  float patchMass = 0.0f;
  for (std::size_t c = 0; c < count; ++c) patchMass += 1.0f / particlesOf(patch[c]).inverseMass[indexOf(patch[c])];
  const float sphereInverseMass = spheres.inverseMass[sphere];
  float patchShare = 1.0f / (1.0f + sphereInverseMass * patchMass);  // w_patch / (w_sphere + w_patch)
  // A patch that the push would take behind the ground or another collider, or that lies on one
  // (a hundredth of the reach further would), rests on it: it stays, the sphere moves, and the
  // friction between them does not drag it along either (the collider carries the sphere's weight
  // through it, and so its friction holds it: shock propagation freezes the support).
  const float pushed = length(move);
  const Vec3 n = pushed > 0.0f ? move / pushed : all[contacts[closest]].normal;
  for (std::size_t c = 0; c < count && patchShare > 0.0f; ++c) {
    const ParticleArrays& p = particlesOf(patch[c]);
    const std::uint32_t v = indexOf(patch[c]);
    const Vec3 to = Vec3{p.x[v], p.y[v], p.z[v]} - move * patchShare - n * (0.01f * reach);
    if (isHeldByColliders(clothOf(patch[c]).colliderContacts, v, to) || restsOnStack(clothOf(patch[c]), v, n)) {
      patchShare = 0.0f;
    }
  }
  // Then Coulomb friction between them: of the sphere's slide over the substep relative to the patch,
  // at most the cloth's coefficient times the normal push is taken off, shared as the push was. The
  // push is that of the whole substep, from where integration put the sphere: the sweeps before this
  // one pushed it too, and this one's alone is whatever they left.
  Vec3 patchMotion{};
  float friction = 0.0f, staticFriction = 0.0f;
  for (std::size_t c = 0; c < count; ++c) {
    const ParticleArrays& p = particlesOf(patch[c]);
    const std::uint32_t v = indexOf(patch[c]);
    patchMotion += Vec3{p.x[v] - p.previousX[v], p.y[v] - p.previousY[v], p.z[v] - p.previousZ[v]};
    friction += clothOf(patch[c]).friction;
    staticFriction += clothOf(patch[c]).staticFriction;
  }
  Vec3 sphereMove = move * (1.0f - patchShare), patchMove = move * -patchShare;
  if (count > 0) {
    const Vec3 position = spheres.position(sphere) + sphereMove;
    const Vec3 relative =
        (position - spheres.previousPosition(sphere)) - (patchMotion / static_cast<float>(count) + patchMove);
    const float normal = std::max(pushed, dot(position - predicted, n));
    const float corners = static_cast<float>(count);
    const Vec3 change = frictionMove(relative, n, normal, friction / corners, staticFriction / corners);
    sphereMove += change * (1.0f - patchShare);
    patchMove -= change * patchShare;
  }
  spheres.moveBy(sphere, sphereMove);
  for (std::size_t c = 0; c < count && patchShare > 0.0f; ++c) {
    ParticleArrays& p = particlesOf(patch[c]);
    const std::uint32_t v = indexOf(patch[c]);
    p.x[v] += patchMove.x;
    p.y[v] += patchMove.y;
    p.z[v] += patchMove.z;
  }
  return deepest;
}

namespace {

// Whether a family's links are rigid sticks (compliance 0, stiffness 1) that carry the cloth. Bend
// links are left out: they resist folding, and the patch folds around the sphere.
bool carries(const Cloth& cloth, ConstraintKind kind) {
  const ConstraintParams& params = cloth.params[static_cast<std::size_t>(kind)];
  return kind != ConstraintKind::Bend && params.compliance == 0.0f && params.stiffness == 1.0f;
}

// A link of a rigid family as a step on the grid: from particle (i, j) to (i + di, j + dj), rest long.
struct GridStep {
  int di = 0, dj = 0;
  float rest = 0.0f;
};
constexpr int kMostGridSteps = 16;

// The links that carry a cloth: on a grid, the steps of its rigid structural and shear links, both
// ways along each; on a mesh, which families are rigid (each particle's links are in the topology).
struct CarryingLinks {
  GridStep steps[kMostGridSteps];
  int stepCount = 0;
  bool rigid[kConstraintKindCount] = {};
  bool any() const { return stepCount > 0 || rigid[0] || rigid[1]; }
};

CarryingLinks carryingLinks(const Cloth& cloth) {
  CarryingLinks links;
  const ClothTopology& topology = *cloth.topology;
  if (!topology.isGrid()) {
    for (int kind = 0; kind < kConstraintKindCount; ++kind)
      links.rigid[kind] = topology.ranges[kind].size() > 0 && carries(cloth, static_cast<ConstraintKind>(kind));
    return links;
  }
  const auto nu = static_cast<std::uint32_t>(topology.resolutionU);
  for (std::size_t b = 0; b < topology.batches.size(); ++b) {
    const auto kind = static_cast<ConstraintKind>(topology.batchKinds[b]);
    if (!carries(cloth, kind) || topology.batches[b].size() == 0) continue;
    const std::uint32_t a = topology.first[topology.batches[b].begin], c = topology.second[topology.batches[b].begin];
    const int di = static_cast<int>(c % nu) - static_cast<int>(a % nu);
    const int dj = static_cast<int>(c / nu) - static_cast<int>(a / nu);
    for (const GridStep step : {GridStep{di, dj, topology.batchRest[b]}, GridStep{-di, -dj, topology.batchRest[b]}}) {
      const bool known = std::any_of(links.steps, links.steps + links.stepCount,
                                     [&](const GridStep& s) { return s.di == step.di && s.dj == step.dj; });
      if (!known && links.stepCount < kMostGridSteps) links.steps[links.stepCount++] = step;
    }
  }
  return links;
}

// The links from the patch (sorted particle keys of one cloth) to the rest of the cloth, each visited
// once: visit(a, b, rest) with a in the patch and b not.
template <typename Visit>
void forEachPatchBoundaryLink(const Cloth& cloth, const std::uint64_t* patch, std::size_t count,
                              const CarryingLinks& links, Visit&& visit) {
  const ClothTopology& topology = *cloth.topology;
  const int nu = topology.resolutionU, nv = topology.resolutionV;
  const std::uint64_t clothKey = patch[0] & ~std::uint64_t{0xffffffffu};
  auto outside = [&](std::uint32_t b) { return !std::binary_search(patch, patch + count, clothKey | b); };
  for (std::size_t k = 0; k < count; ++k) {
    const auto a = static_cast<std::uint32_t>(patch[k]);
    if (!topology.isGrid()) {
      for (std::uint32_t e = topology.linkStart[a]; e < topology.linkStart[a + 1]; ++e) {
        if (links.rigid[topology.linkKind[e]] && outside(topology.linkOther[e]))
          visit(a, topology.linkOther[e], topology.linkRest[e]);
      }
      continue;
    }
    const int i = static_cast<int>(a) % nu, j = static_cast<int>(a) / nu;
    for (int s = 0; s < links.stepCount; ++s) {
      const int bi = i + links.steps[s].di, bj = j + links.steps[s].dj;
      if (bi < 0 || bj < 0 || bi >= nu || bj >= nv) continue;
      const auto b = static_cast<std::uint32_t>(bj * nu + bi);
      if (outside(b)) visit(a, b, links.steps[s].rest);
    }
  }
}

// The translations of the two bodies, A (patch, and sphere if it is in) and B (the rest of the
// cloth), that take the stretch out of the links between them: each stretched link is projected as
// between two particles of the bodies' masses, the bodies' moves accumulated, over a few passes
// (the links pull in different directions, and each pass sees the moves of the one before).
struct BodyMoves {
  Vec3 a, b;
};
BodyMoves separateBodies(const Cloth& cloth, const std::uint64_t* patch, std::size_t count, const CarryingLinks& links,
                         float inverseMassA, float inverseMassB) {
  constexpr int kPasses = 8;
  const ParticleArrays& p = cloth.particles;
  BodyMoves moves;
  for (int pass = 0; pass < kPasses; ++pass) {
    forEachPatchBoundaryLink(cloth, patch, count, links, [&](std::uint32_t a, std::uint32_t b, float rest) {
      const Vec3 offset = (positionOf(p, b) + moves.b) - (positionOf(p, a) + moves.a);
      const float distance = length(offset);
      if (distance <= rest) return;
      const float lambda = (distance - rest) / (distance * (inverseMassA + inverseMassB));
      moves.a += offset * (inverseMassA * lambda);
      moves.b -= offset * (inverseMassB * lambda);
    });
  }
  return moves;
}

// How far past its rest length a link between the patch and the rest of the cloth may be before the
// two are carried towards each other: below it the sweeps keep up by themselves.
constexpr float kCarrySlack = 0.01f;

void translateParticles(ParticleArrays& p, Vec3 move) {
  for (std::size_t k = 0; k < p.size(); ++k) p.x[k] += move.x;
  for (std::size_t k = 0; k < p.size(); ++k) p.y[k] += move.y;
  for (std::size_t k = 0; k < p.size(); ++k) p.z[k] += move.z;
}

// Whether some particle of the cloth lies on a collider (planeUnder).
bool liesOnColliders(const Cloth& cloth) {
  if (cloth.colliderContacts.count == 0 && cloth.colliderContacts.halfSpaceCount == 0) return false;
  const ParticleArrays& p = cloth.particles;
  const float gap = kLyingGapInThicknesses * cloth.thickness;
  for (std::uint32_t k = 0; k < p.size(); ++k) {
    if (planeUnder(cloth.colliderContacts, k, positionOf(p, k), gap) != nullptr) return true;
  }
  return false;
}

// Carries one free cloth along with the sphere that presses `patch` (its sorted keys, all of this
// cloth) in direction `pressing`.
void carryOneCloth(Cloth& cloth, SpherePool& spheres, std::uint32_t sphere, const std::uint64_t* patch,
                   std::size_t count, Vec3 pressing) {
  const CarryingLinks links = carryingLinks(cloth);
  if (!links.any()) return;
  ParticleArrays& p = cloth.particles;
  bool lagging = false;
  forEachPatchBoundaryLink(cloth, patch, count, links, [&](std::uint32_t a, std::uint32_t b, float rest) {
    lagging = lagging || length(positionOf(p, b) - positionOf(p, a)) > rest * (1.0f + kCarrySlack);
  });
  // A cloth that lies on a collider is not one body: what lies on the collider is held there, and
  // the rest hangs from it or lies in folds on it. Moved as one towards the patch, the whole of it
  // took the pull of the links round the patch as velocity: a 10 kg ball at 40 m/s hitting the side
  // of the 64 x 64 test pile threw all of it up at 10 m/s, 6 m high. Its sweeps take up the lag.
  if (!lagging || liesOnColliders(cloth)) return;
  float patchMass = 0.0f, clothMass = 0.0f;
  for (std::size_t k = 0; k < count; ++k) patchMass += 1.0f / p.inverseMass[static_cast<std::uint32_t>(patch[k])];
  for (std::size_t k = 0; k < p.size(); ++k) clothMass += 1.0f / p.inverseMass[k];
  const float restMass = clothMass - patchMass;
  if (!(restMass > 0.0f)) return;  // the patch is the whole cloth
  const float sphereMass = 1.0f / spheres.inverseMass[sphere];
  BodyMoves moves = separateBodies(cloth, patch, count, links, 1.0f / (sphereMass + patchMass), 1.0f / restMass);
  // The links pull the patch off the sphere (the cloth whips ahead of it): a contact does not pull,
  // so the patch goes without the sphere.
  const bool withSphere = dot(moves.a, pressing) >= 0.0f;
  if (!withSphere) moves = separateBodies(cloth, patch, count, links, 1.0f / patchMass, 1.0f / restMass);
  translateParticles(p, moves.b);
  const Vec3 patchMove = moves.a - moves.b;
  for (std::size_t k = 0; k < count; ++k) {
    const auto v = static_cast<std::uint32_t>(patch[k]);
    p.x[v] += patchMove.x;
    p.y[v] += patchMove.y;
    p.z[v] += patchMove.z;
  }
  if (withSphere) spheres.moveBy(sphere, moves.a);
}

}  // namespace

void carryFreeClothAlong(std::span<Cloth> cloths, SpherePool& spheres, std::uint32_t sphere,
                         const SphereClothContact* all, std::span<const std::uint32_t> contacts, PushScratch scratch) {
  // The contacts the sphere presses now, and the direction it presses them in.
  float* depth = scratch.floats;
  Vec3 pressing{};
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const SphereClothContact& contact = all[contacts[i]];
    const Cloth& cloth = cloths[contact.cloth];
    depth[i] = cloth.isHeld() ? -1.0f : sphereClothDepth(cloth, spheres, contact);
    if (depth[i] > 0.0f) pressing += contact.normal * depth[i];
  }
  std::uint64_t* patch = scratch.corners;
  const std::size_t count = gatherFreePatch(cloths, all, contacts, depth, patch);
  for (std::size_t first = 0; first < count;) {
    std::size_t end = first;
    while (end < count && (patch[end] >> 32) == (patch[first] >> 32)) ++end;
    Cloth& cloth = cloths[patch[first] >> 32];
    carryOneCloth(cloth, spheres, sphere, patch + first, end - first, pressing);
    first = end;
  }
}

}  // namespace drape
