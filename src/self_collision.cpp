#include "self_collision.h"

#include <algorithm>
#include <cmath>

#include "also_for_avx2.h"
#include "sphere_cloth.h"

// Self-collision's contacts (self_collision.h): at each substep's start, which candidates may push in
// it and on which side; their projection in each sweep, with Coulomb friction; and the support a
// stack of cloth gives a sphere pressing it. The candidates are found by self_search.cpp.

namespace drape {
namespace {

// A particle that a contact pushed out in the substep and that is no farther than this many
// thicknesses clear of its triangle since still touches it, for friction.
constexpr float kTouchingInThicknesses = 0.05f;
// A particle still this many thicknesses on the wrong side of a triangle at the start of a substep,
// after the last substep's sweeps pushed it back, is taken to be on that side: a tangle (a fold the
// cloth started in, a crossing through an edge) that the sweeps cannot undo, and pulling it back
// through the cloth would only tear the folds apart.
constexpr float kGiveUpDepthInThicknesses = 2.0f;
// What a substep's contacts may pass along to a pair beyond its predicted motion, in its thickness
// (updateSelfContactSides' reach).
constexpr float kPassedAlongInThicknesses = 0.25f;

// A triangle's plane: what every particle's footing on it shares, computed once for the contacts
// of one triangle (they are consecutive in the list) until one of them moves its corners.
struct TriangleFrame {
  Vec3 a, b, c;
  Vec3 n;       // (b - a) x (c - a)
  Vec3 normal;  // unit
  float inverseArea2 = 0.0f;
  bool valid = false;  // false for a triangle collapsed to a segment or a point
};

TriangleFrame frameOf(Vec3 a, Vec3 b, Vec3 c) {
  TriangleFrame t{a, b, c, cross(b - a, c - a), {}, 0.0f, false};
  const float area2 = lengthSquared(t.n);
  if (!(area2 > 0.0f)) return t;
  t.inverseArea2 = 1.0f / area2;
  t.normal = t.n * (1.0f / std::sqrt(area2));
  t.valid = true;
  return t;
}

// The ball round a triangle's corners, about their mean: a point farther than its radius from the
// centre is at least that much less away from every point of the triangle.
struct TriangleBall {
  Vec3 centre;
  float radius = 0.0f;
};

TriangleBall ballOf(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 centre = (a + b + c) * (1.0f / 3.0f);
  const float radius2 = std::max({lengthSquared(a - centre), lengthSquared(b - centre), lengthSquared(c - centre)});
  return {centre, std::sqrt(radius2)};
}

// Whether a point may lie within `distance` of a triangle, by its ball.
bool mayBeWithin(const TriangleBall& ball, Vec3 x, float distance) {
  const float within = ball.radius + distance;
  return lengthSquared(x - ball.centre) < within * within;
}

// A particle's height over a triangle's plane, and the barycentric weights of its foot there.
struct Footing {
  float height = 0.0f;  // along the unit normal (b - a) x (c - a)
  Vec3 normal;          // unit
  float weights[3] = {0.0f, 0.0f, 0.0f};
  bool valid = false;  // false for a triangle collapsed to a segment or a point
};

float heightOver(const TriangleFrame& t, Vec3 x) { return dot(x - t.a, t.normal); }

Footing footingOf(const TriangleFrame& t, Vec3 x) {
  Footing f;
  if (!t.valid) return f;
  // Weights of the foot: the areas of the sub-triangles it makes, signed along n.
  f.weights[0] = dot(cross(t.b - x, t.c - x), t.n) * t.inverseArea2;
  f.weights[1] = dot(cross(t.c - x, t.a - x), t.n) * t.inverseArea2;
  f.weights[2] = 1.0f - f.weights[0] - f.weights[1];
  f.normal = t.normal;
  f.height = heightOver(t, x);
  f.valid = true;
  return f;
}

bool isOverFace(const Footing& f) { return f.weights[0] >= 0.0f && f.weights[1] >= 0.0f && f.weights[2] >= 0.0f; }

}  // namespace

namespace {

// A triangle at the start of a substep, for telling cheaply which of its contacts may push in it:
// the ball round its corners, and how they move in the substep (their mean displacement x - x_prev,
// the integration's prediction, and how far the farthest strays from it).
struct TriangleReach {
  TriangleBall ball;
  Vec3 meanMove;
  float spread = 0.0f;
};

TriangleReach reachOf(const ParticleArrays& q, const std::uint32_t* corners) {
  const TriangleBall ball = ballOf(previousOf(q, corners[0]), previousOf(q, corners[1]), previousOf(q, corners[2]));
  const Vec3 d0 = displacementOf(q, corners[0]), d1 = displacementOf(q, corners[1]), d2 = displacementOf(q, corners[2]);
  const Vec3 mean = (d0 + d1 + d2) * (1.0f / 3.0f);
  const float spread2 = std::max({lengthSquared(d0 - mean), lengthSquared(d1 - mean), lengthSquared(d2 - mean)});
  return {ball, mean, std::sqrt(spread2)};
}

// How near its triangle a particle (moving by `move` in the substep) must be at the substep's start
// to come within the thickness in it. The sweeps move the pair from its inertial prediction by what
// links and contacts do, taken to be no more than the prediction itself: so it may close by twice
// the relative displacement predicted and the corners' spread, and by a quarter of the thickness
// for what contacts pass along.
float pushReach(const TriangleReach& t, Vec3 move, float thickness) {
  return thickness + 2.0f * (length(move - t.meanMove) + t.spread) + kPassedAlongInThicknesses * thickness;
}

// A particle over the face and through it by less than the depth given up on must be pushed back
// however it moves: a contact whose particle is on the wrong side reaches at least that far.
float throughReach(float reach, float thickness) { return std::max(reach, kGiveUpDepthInThicknesses * thickness); }

// The squared altitudes of a triangle onto each corner's opposite edge: a point whose foot has
// weight w < 0 for a corner lies at least -w times that altitude outside the edge.
struct EdgeAltitudes {
  float squared[3] = {0.0f, 0.0f, 0.0f};
};

EdgeAltitudes altitudesOf(const TriangleFrame& t) {
  EdgeAltitudes h;
  const float area2 = lengthSquared(t.n);  // (twice the area) squared
  const float edge2[3] = {lengthSquared(t.c - t.b), lengthSquared(t.a - t.c), lengthSquared(t.b - t.a)};
  for (int k = 0; k < 3; ++k) h.squared[k] = edge2[k] > 0.0f ? area2 / edge2[k] : 0.0f;
  return h;
}

// The least distance, squared, from a particle to the triangle its footing is on: its height, and
// beyond the edges how far its foot lies outside the farthest edge's line. The ball round the
// corners bounds it loosely, by the triangle's size; this by the triangle itself.
float leastDistanceSquared(const EdgeAltitudes& h, const Footing& f) {
  float outside2 = 0.0f;
  for (int k = 0; k < 3; ++k) {
    if (f.weights[k] < 0.0f) outside2 = std::max(outside2, f.weights[k] * f.weights[k] * h.squared[k]);
  }
  return f.height * f.height + outside2;
}

// A contact whose side is not known: it was too far from its triangle to keep one (it is decided
// again by the sign of its height when it comes near).
constexpr float kSideUnknown = 0.0f;

}  // namespace

DRAPE_ALSO_FOR_AVX2 void updateSelfContactSides(std::span<const Cloth> cloths, SelfCollision& state) {
  std::uint32_t reached = UINT32_MAX, framed = UINT32_MAX;  // the slots whose reach and frame are at hand
  TriangleReach reach;
  TriangleFrame frame;
  EdgeAltitudes altitudes;
  state.activeCount = 0;
  for (std::uint32_t i = 0; i < state.contactCount; ++i) {
    SelfContact& contact = state.contacts[i];
    const Cloth& owner = cloths[contact.triangleCloth];
    const Cloth& cloth = cloths[contact.particleCloth];
    const std::uint32_t* corners = &owner.topology->triangles[3 * contact.triangle];
    const ParticleArrays& q = owner.particles;
    if (contact.slot != reached) {
      reach = reachOf(q, corners);
      reached = contact.slot;
    }
    const Vec3 start = previousOf(cloth.particles, contact.particle);
    const float thickness = pairThickness(cloth, owner);
    // Too far to meet in this substep, it cannot come through the face in it either: the side it
    // had tells nothing then, and it is decided afresh when the particle comes near. The ball round
    // the corners tells most such cheaply; the triangle itself, the rest.
    const float within = pushReach(reach, displacementOf(cloth.particles, contact.particle), thickness);
    if (!mayBeWithin(reach.ball, start, throughReach(within, thickness))) {
      contact.side = kSideUnknown;
      continue;
    }
    if (contact.slot != framed) {
      frame = frameOf(previousOf(q, corners[0]), previousOf(q, corners[1]), previousOf(q, corners[2]));
      altitudes = altitudesOf(frame);
      framed = contact.slot;
    }
    if (!frame.valid) {  // a collapsed triangle: the solve looks again if it knows a side
      if (contact.side != kSideUnknown) state.active[state.activeCount++] = i;
      continue;
    }
    // On the side it keeps (or one not yet decided, which it will be on), it may push only from
    // within reach; on the other, from within the depth given up on too. The height alone bounds
    // the distance, and tells most apart before the foot's weights are needed.
    const float height = heightOver(frame, start);
    const bool wrongSide = contact.side != kSideUnknown &&
                           (dot(frame.normal, contact.normal) >= 0.0f ? contact.side : -contact.side) * height < 0.0f;
    const float farthest = wrongSide ? throughReach(within, thickness) : within;
    if (height * height > farthest * farthest) {
      contact.side = kSideUnknown;
      continue;
    }
    const Footing f = footingOf(frame, start);
    if (leastDistanceSquared(altitudes, f) > farthest * farthest) {
      contact.side = kSideUnknown;
      continue;
    }
    state.active[state.activeCount++] = i;
    const float side = dot(f.normal, contact.normal) >= 0.0f ? contact.side : -contact.side;
    if (contact.side == kSideUnknown || !isOverFace(f) || side * f.height < -kGiveUpDepthInThicknesses * thickness) {
      contact.side = f.height >= 0.0f ? 1.0f : -1.0f;
    } else if (dot(f.normal, contact.normal) < 0.0f) {
      contact.side = -contact.side;  // the triangle folded over since: the same side of the cloth
    }
    contact.normal = f.normal;
  }
  std::fill(state.pushed.data(), state.pushed.data() + state.activeCount, 0.0f);
  std::fill(state.braked.data(), state.braked.data() + state.activeCount, 0.0f);
}

namespace {

// Where a contact pushes: the unit direction from the triangle to the particle, how far short of
// the thickness the particle is along it (negative: how far clear), and the weights of the
// triangle's point it pushes from.
struct SelfPush {
  Vec3 direction;
  float depth = 0.0f;  // > 0 when the particle must move
  float weights[3] = {0.0f, 0.0f, 0.0f};
  bool valid = false;  // false where the contact keeps nothing (going round an edge, or on the point)
};

// Over the face, the particle keeps its side of the plane, a thickness out: C = side (x - a).n -
// thickness >= 0, with the gradient of the point under it (the normal's own turn left out, as in
// PBD's triangle-point constraint). Beyond an edge, on its side of the plane, it keeps a thickness
// from the triangle's nearest point (Bridson et al. 2002's proximity), so that no crack opens between
// neighbouring triangles; beyond an edge and under the plane it is going round the edge, not through
// the face, and is left alone.
SelfPush pushOf(Vec3 a, Vec3 b, Vec3 c, Vec3 x, float side, float thickness, const Footing& f) {
  SelfPush push;
  const float height = f.height * side;
  if (isOverFace(f)) {
    push.direction = f.normal * side;
    push.depth = thickness - height;
    for (int k = 0; k < 3; ++k) push.weights[k] = f.weights[k];
    push.valid = true;
    return push;
  }
  if (height < 0.0f) return push;
  const ClosestPoint nearest = closestOnTriangle(a, b, c, x);
  const Vec3 away = x - nearest.point;
  const float distance2 = lengthSquared(away);
  if (!(distance2 > 0.0f)) return push;
  const float distance = std::sqrt(distance2);
  push.direction = away * (1.0f / distance);
  push.depth = thickness - distance;
  for (int k = 0; k < 3; ++k) push.weights[k] = nearest.weights[k];
  push.valid = true;
  return push;
}

void moveBy(ParticleArrays& arrays, std::uint32_t k, Vec3 by) {
  arrays.x[k] += by.x;
  arrays.y[k] += by.y;
  arrays.z[k] += by.z;
}

// The inverse masses a contact shares its moves by: the particle's, its triangle's corners' weighted
// by the point's weights, and the constraint's denominator.
struct ContactMasses {
  float particle = 0.0f;
  float corner[3] = {0.0f, 0.0f, 0.0f};
  float denominator = 0.0f;
};

ContactMasses massesOf(float particleInverseMass, const float* cornerInverseMass, const std::uint32_t* corners,
                       const float* weights) {
  ContactMasses m;
  m.particle = particleInverseMass;
  m.denominator = particleInverseMass;
  for (int k = 0; k < 3; ++k) {
    m.corner[k] = cornerInverseMass[corners[k]];
    m.denominator += m.corner[k] * weights[k] * weights[k];
  }
  return m;
}

// Moves the particle and the triangle's point by `relative` apart, shared out by their inverse
// masses. The weights sum to 1, so the moves of the four points cancel: momentum is kept.
void moveApart(ParticleArrays& p, std::uint32_t particle, ParticleArrays& q, const std::uint32_t* corners,
               const float* weights, const ContactMasses& m, Vec3 relative) {
  const Vec3 move = relative * (1.0f / m.denominator);
  moveBy(p, particle, move * m.particle);
  for (int k = 0; k < 3; ++k) moveBy(q, corners[k], move * (-m.corner[k] * weights[k]));
}

// Where a particle went in the substep so far: x - x_prev.
Vec3 substepMotionOf(const ParticleArrays& p, std::uint32_t k) {
  return {p.x[k] - p.previousX[k], p.y[k] - p.previousY[k], p.z[k] - p.previousZ[k]};
}

struct FrictionCoefficients {
  float kinetic = 0.0f, stuck = 0.0f;
};

// Coulomb friction on what the particle slid over the triangle's point in the substep so far,
// bounded by how far the contact pushed the two apart in it (`pushed`): all of the slide while it is
// within the static coefficient times the push (the particle sticks), else as much as the kinetic
// coefficient times the push allows, less what earlier sweeps took off (`braked`), so a slide is
// braked once however many sweeps look at it. Returns whether it moved them.
bool holdByFriction(ParticleArrays& p, std::uint32_t particle, ParticleArrays& q, const std::uint32_t* corners,
                    const SelfPush& push, const ContactMasses& masses, float pushed, float& braked,
                    FrictionCoefficients mu) {
  if (!(pushed > 0.0f)) return false;
  Vec3 under{};  // the triangle's point's motion in the substep
  for (int k = 0; k < 3; ++k) under += substepMotionOf(q, corners[k]) * push.weights[k];
  const Vec3 slid = substepMotionOf(p, particle) - under;
  const Vec3 slide = slid - push.direction * dot(slid, push.direction);
  const float sliding = length(slide);
  if (!(sliding > 0.0f)) return false;
  // Whether it sticks is told by the slide friction found, what is left of it and what it took off.
  const float removed =
      sliding + braked <= mu.stuck * pushed ? sliding : std::min(sliding, std::max(0.0f, mu.kinetic * pushed - braked));
  if (!(removed > 0.0f)) return false;
  moveApart(p, particle, q, corners, push.weights, masses, slide * (-removed / sliding));
  braked += removed;
  return true;
}

// The coefficient between two cloths: the geometric mean of theirs (as Box2D and Jolt combine
// friction), so a cloth with none slides on any other.
float pairFriction(float a, float b) { return std::sqrt(a * b); }

}  // namespace

DRAPE_ALSO_FOR_AVX2 float solveSelfContacts(std::span<Cloth> cloths, SelfCollision& state) {
  float deepest = 0.0f;
  std::uint32_t framed = UINT32_MAX;  // the slot whose frame is at hand (none after a move)
  std::uint32_t balled = UINT32_MAX;  // the slot whose ball is at hand (made only when asked for)
  TriangleFrame frame;
  TriangleBall ball;
  for (std::uint32_t a = 0; a < state.activeCount; ++a) {
    const SelfContact& contact = state.contacts[state.active[a]];
    Cloth& owner = cloths[contact.triangleCloth];
    Cloth& cloth = cloths[contact.particleCloth];
    const std::uint32_t* corners = &owner.topology->triangles[3 * contact.triangle];
    ParticleArrays& q = owner.particles;
    ParticleArrays& p = cloth.particles;
    const std::uint32_t ia = corners[0], ib = corners[1], ic = corners[2], ix = contact.particle;
    if (contact.slot != framed) {
      frame = frameOf(positionOf(q, ia), positionOf(q, ib), positionOf(q, ic));
      framed = contact.slot;
      balled = UINT32_MAX;
    }
    if (!frame.valid) continue;
    const Vec3 x = positionOf(p, ix);
    const float thickness = pairThickness(cloth, owner);
    const float side = dot(frame.normal, contact.normal) >= 0.0f ? contact.side : -contact.side;
    float& pushed = state.pushed[a];  // how far it pushed the two apart in the substep's sweeps so far
    // A thickness or more out on its side, the particle is clear of the face and of every point of
    // the triangle beyond its edges (no nearer than the plane); on its side and a thickness out of
    // the triangle's ball, it is clear of all of it: most contacts end here, but for those that
    // pushed in the substep, whose friction may still hold. (Through the plane it is pushed back
    // over the face however deep it went, so the ball cannot rule it out.)
    const float height = heightOver(frame, x) * side;
    if (pushed == 0.0f && height >= thickness) continue;
    if (pushed == 0.0f && height >= 0.0f) {
      if (balled != framed) {
        ball = ballOf(frame.a, frame.b, frame.c);
        balled = framed;
      }
      if (!mayBeWithin(ball, x, thickness)) continue;
    }
    const Footing f = footingOf(frame, x);
    const SelfPush push = pushOf(frame.a, frame.b, frame.c, x, side, thickness, f);
    // Clear by more than a touch, a particle that was pushed has left the triangle.
    if (!push.valid || push.depth < -kTouchingInThicknesses * thickness) continue;
    const ContactMasses masses = massesOf(p.inverseMass[ix], q.inverseMass.data(), corners, push.weights);
    if (!(masses.denominator > 0.0f)) continue;
    if (push.depth > 0.0f) {
      moveApart(p, ix, q, corners, push.weights, masses, push.direction * push.depth);
      pushed += push.depth;
      if (thickness > 0.0f) deepest = std::max(deepest, push.depth / thickness);
    }
    // (Friction only where the contact pushed in the substep: most never do.)
    const bool braked = pushed > 0.0f && holdByFriction(p, ix, q, corners, push, masses, pushed, state.braked[a],
                                                        {pairFriction(cloth.friction, owner.friction),
                                                         pairFriction(cloth.staticFriction, owner.staticFriction)});
    if (push.depth > 0.0f || braked) framed = UINT32_MAX;  // the corners moved
  }
  return deepest;
}

namespace {

// A contact touches, for the stack, within this many thicknesses of its own (as a particle lies on a
// collider within kLyingGapInThicknesses of its plane): layers at rest lie a thickness apart, or a
// little less where gravity and the sweeps press them together; farther, what lies above falls
// before it presses.
constexpr float kStackGapInThicknesses = kLyingGapInThicknesses;
// A support holds pushes within 60 degrees of its direction: a push along the surface it lies on
// moves the particle over it, not into it.
constexpr float kStackHoldsCosine = 0.5f;
// Sweeps over the touching contacts at most: each takes the support up by a layer or more (a pile
// of the 64 x 64 test cloth is a few layers deep).
constexpr int kMostStackSweeps = 16;

// Seeds the stack: the particles of a self-colliding cloth that lie on a collider, held from the
// collider's normal.
void seedStackOnColliders(Cloth& cloth) {
  const ParticleArrays& p = cloth.particles;
  const ColliderContactList& list = cloth.colliderContacts;
  const float gap = kLyingGapInThicknesses * cloth.thickness;
  StackSupport* support = cloth.stackSupport.data();
  std::fill(support, support + p.size(), StackSupport{});
  // As planeUnder takes them: the half-spaces first, in order, then each particle's own planes.
  for (std::uint32_t h = 0; h < list.halfSpaceCount; ++h) {
    const ColliderContact& plane = list.halfSpaces[h];
    for (std::uint32_t k = 0; k < p.size(); ++k) {
      if (support[k].layer == 0 && dot(plane.normal, positionOf(p, k)) < plane.offset + gap)
        support[k] = {plane.normal, 1};
    }
  }
  for (std::uint32_t i = 0; i < list.count; ++i) {
    const ColliderContact& plane = list.contacts[i];
    StackSupport& own = support[plane.body];
    if (own.layer == 0 && dot(plane.normal, positionOf(p, plane.body)) < plane.offset + gap) own = {plane.normal, 1};
  }
}

// The push of an active contact with the positions now (invalid where it keeps nothing).
SelfPush touchingPush(std::span<const Cloth> cloths, const SelfContact& contact) {
  const Cloth& owner = cloths[contact.triangleCloth];
  const Cloth& cloth = cloths[contact.particleCloth];
  const std::uint32_t* corners = &owner.topology->triangles[3 * contact.triangle];
  const ParticleArrays& q = owner.particles;
  const TriangleFrame frame = frameOf(positionOf(q, corners[0]), positionOf(q, corners[1]), positionOf(q, corners[2]));
  if (!frame.valid || contact.side == kSideUnknown) return {};
  const float side = dot(frame.normal, contact.normal) >= 0.0f ? contact.side : -contact.side;
  const Vec3 x = positionOf(cloth.particles, contact.particle);
  SelfPush push = pushOf(frame.a, frame.b, frame.c, x, side, pairThickness(cloth, owner), footingOf(frame, x));
  if (push.depth < -kStackGapInThicknesses * pairThickness(cloth, owner)) push.valid = false;
  return push;
}

// Carries support across one touching contact, either way: to the particle from the triangle's
// corners that hold it (half of its weight or more), or to the corners from the particle. Returns
// whether some particle got a support.
bool carrySupport(std::span<Cloth> cloths, const SelfContact& contact, const SelfPush& push) {
  StackSupport* corners = cloths[contact.triangleCloth].stackSupport.data();
  const std::uint32_t* corner = &cloths[contact.triangleCloth].topology->triangles[3 * contact.triangle];
  StackSupport& particle = cloths[contact.particleCloth].stackSupport[contact.particle];
  const Vec3 up = push.direction;  // from the triangle to the particle
  bool carried = false;
  if (particle.layer == 0) {
    float held = 0.0f;
    std::uint32_t layer = 0;
    for (int k = 0; k < 3; ++k) {
      const StackSupport& under = corners[corner[k]];
      if (under.layer == 0 || dot(under.from, up) <= kStackHoldsCosine) continue;
      held += push.weights[k];
      layer = std::max(layer, under.layer);
    }
    if (held >= 0.5f) {
      particle = {up, layer + 1};
      carried = true;
    }
  } else if (dot(particle.from, up) < -kStackHoldsCosine) {
    for (int k = 0; k < 3; ++k) {
      StackSupport& over = corners[corner[k]];
      if (over.layer != 0 || push.weights[k] <= 0.0f) continue;
      over = {up * -1.0f, particle.layer + 1};
      carried = true;
    }
  }
  return carried;
}

}  // namespace

void findStackSupport(std::span<Cloth> cloths, SelfCollision& state, bool pressed) {
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    cloths[c].stacked = pressed && state.collides(c) && !cloths[c].asleep;
    if (cloths[c].stacked) seedStackOnColliders(cloths[c]);
  }
  if (!pressed) return;
  std::uint32_t count = 0;
  for (std::uint32_t a = 0; a < state.activeCount; ++a) {
    const SelfContact& contact = state.contacts[state.active[a]];
    if (!cloths[contact.triangleCloth].stacked || !cloths[contact.particleCloth].stacked) continue;
    if (touchingPush(cloths, contact).valid) state.touching[count++] = state.active[a];
  }
  // Up the stack a layer or more a sweep, in the list's order and back (a layer's contacts may come
  // before or after those of the layer it lies on), until no particle gets a support.
  for (int sweep = 0; sweep < kMostStackSweeps; ++sweep) {
    bool carried = false;
    for (std::uint32_t i = 0; i < count; ++i) {
      const SelfContact& contact = state.contacts[state.touching[sweep % 2 == 0 ? i : count - 1 - i]];
      carried = carrySupport(cloths, contact, touchingPush(cloths, contact)) || carried;
    }
    if (!carried) break;
  }
}

bool restsOnStack(const Cloth& cloth, std::uint32_t v, Vec3 n) {
  if (!cloth.stacked) return false;
  const StackSupport& support = cloth.stackSupport[v];
  return support.layer > 1 && dot(support.from, n) > kStackHoldsCosine;
}

}  // namespace drape
