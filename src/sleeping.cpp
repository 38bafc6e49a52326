#include "sleeping.h"

#include <algorithm>
#include <cmath>

#include "contacts.h"

namespace drape {
namespace {

float largestSide(const Aabb& box) {
  const Vec3 e = box.max - box.min;
  return std::max({e.x, e.y, e.z});
}

// Whether every particle of [begin, end) moved less than sqrt(limitSquared) over the last substep. In
// blocks whose test is branch-free (an OR of comparisons, which vectorises and does not depend on the
// order), so a moving cloth is found moving after its first moving block. A NaN counts as moving.
bool particlesStill(const ParticleArrays& p, std::uint32_t begin, std::uint32_t end, float limitSquared) {
  constexpr std::uint32_t kBlock = 512;
  const float* x = p.x.data();
  const float* y = p.y.data();
  const float* z = p.z.data();
  const float* px = p.previousX.data();
  const float* py = p.previousY.data();
  const float* pz = p.previousZ.data();
  for (std::uint32_t first = begin; first < end; first += kBlock) {
    const std::uint32_t last = std::min(end, first + kBlock);
    std::uint32_t moving = 0;
    for (std::uint32_t k = first; k < last; ++k) {
      const float dx = x[k] - px[k], dy = y[k] - py[k], dz = z[k] - pz[k];
      moving |= static_cast<std::uint32_t>(!(dx * dx + dy * dy + dz * dz < limitSquared));
    }
    if (moving != 0) return false;
  }
  return true;
}

// Whether the cloth's particles all moved less than `limit` metres over the last substep (split between
// the pool's threads as the cloth's other stages are; the answer does not depend on the split).
bool clothStill(const Cloth& cloth, float limit, ThreadPool& pool) {
  const ParticleArrays& p = cloth.particles;
  const float limitSquared = limit * limit;
  const float moving = parallelMaxOverRange(pool, splitsNow(cloth, pool), static_cast<std::uint32_t>(p.size()),
                                            [&](std::uint32_t begin, std::uint32_t end) {
                                              return particlesStill(p, begin, end, limitSquared) ? 0.0f : 1.0f;
                                            });
  return moving == 0.0f;
}

// Union-find over the nodes, the smaller root becoming the parent (deterministic, order-free).
std::uint32_t findGroup(AlignedArray<std::uint32_t>& group, std::uint32_t node) {
  while (group[node] != node) {
    group[node] = group[group[node]];  // path halving
    node = group[node];
  }
  return node;
}

void unite(AlignedArray<std::uint32_t>& group, std::uint32_t a, std::uint32_t b) {
  a = findGroup(group, a);
  b = findGroup(group, b);
  if (a == b) return;
  if (a < b)
    group[b] = a;
  else
    group[a] = b;
}

// The contact boxes of the live spheres into state.boxes, the slots of those that are asleep (or, with
// asleep false, awake) into state.members; returns how many, and the largest side of any box.
std::uint32_t listSpheres(const SpherePool& spheres, float thickest, bool asleep, SleepState& state, float& largest) {
  std::uint32_t count = 0;
  largest = 0.0f;
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] == 0) continue;
    state.boxes[k] = sphereContactBox(spheres, k, thickest);
    largest = std::max(largest, largestSide(state.boxes[k]));
    if ((spheres.asleep[k] != 0) == asleep) state.members[count++] = k;
  }
  return count;
}

// Cells a little larger than every box, so that rounding cannot make a box span three (as gatherContacts).
float cellSizeFor(float largest) { return largest * 1.01f + 1e-4f; }

}  // namespace

void reserveSleepState(SleepState& state, std::size_t cloths, int sphereCapacity) {
  const auto spheres = static_cast<std::size_t>(sphereCapacity);
  const std::size_t nodes = cloths + spheres;
  if (state.boxes.size() != spheres) {
    state.boxes = AlignedArray<Aabb>(spheres);
    state.members = AlignedArray<std::uint32_t>(spheres);
    state.grid = SphereGrid(sphereCapacity);
  }
  // Sphere nodes follow the cloth nodes: more cloths move them, so every node array is remade (the
  // groups live only within one updateSleep, the queue within one wakeReachedBodies).
  if (state.group.size() < nodes) {
    const std::size_t room = std::max(nodes, 2 * state.clothCapacity + spheres);
    state.clothCapacity = static_cast<std::uint32_t>(room - spheres);
    state.group = AlignedArray<std::uint32_t>(room);
    state.groupStillSteps = AlignedArray<std::uint32_t>(room);
    state.disturbed = AlignedArray<std::uint8_t>(room);
    state.queue = AlignedArray<std::uint32_t>(room);
  }
}

void sleepCloth(Cloth& cloth, SleepState& state) {
  if (cloth.asleep) return;
  ParticleArrays& p = cloth.particles;
  const std::size_t n = p.size();
  std::copy(p.x.data(), p.x.data() + n, p.previousX.data());
  std::copy(p.y.data(), p.y.data() + n, p.previousY.data());
  std::copy(p.z.data(), p.z.data() + n, p.previousZ.data());
  std::fill(p.carryX.data(), p.carryX.data() + n, 0.0f);
  std::fill(p.carryY.data(), p.carryY.data() + n, 0.0f);
  std::fill(p.carryZ.data(), p.carryZ.data() + n, 0.0f);
  updateClothBounds(cloth);  // of the positions it sleeps at: what wakes it looks at these
  cloth.asleep = true;
  cloth.stillSteps = 0;
  ++state.sleeping;
}

void wakeCloth(Cloth& cloth, SleepState& state) {
  if (!cloth.asleep) return;
  cloth.asleep = false;
  cloth.stillSteps = 0;
  --state.sleeping;
}

void sleepSphere(SpherePool& spheres, std::uint32_t k, SleepState& state) {
  if (spheres.asleep[k] != 0) return;
  spheres.previousX[k] = spheres.x[k];
  spheres.previousY[k] = spheres.y[k];
  spheres.previousZ[k] = spheres.z[k];
  spheres.carryX[k] = spheres.carryY[k] = spheres.carryZ[k] = 0.0f;
  spheres.sleepingInverseMass[k] = spheres.inverseMass[k];
  spheres.inverseMass[k] = 0.0f;
  spheres.asleep[k] = 1;
  spheres.stillSteps[k] = 0;
  ++state.sleeping;
}

void wakeSphere(SpherePool& spheres, std::uint32_t k, SleepState& state) {
  if (spheres.asleep[k] == 0) return;
  spheres.inverseMass[k] = spheres.sleepingInverseMass[k];
  spheres.asleep[k] = 0;
  spheres.stillSteps[k] = 0;
  --state.sleeping;
}

void wakeEverything(std::span<Cloth> cloths, SpherePool& spheres, SleepState& state) {
  if (state.sleeping == 0) return;
  for (Cloth& cloth : cloths) wakeCloth(cloth, state);
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] != 0) wakeSphere(spheres, k, state);
  }
}

void wakeBodiesNear(const Aabb& box, std::span<Cloth> cloths, SpherePool& spheres, SleepState& state) {
  if (state.sleeping == 0) return;
  const float thickest = thickestCloth(cloths);
  for (Cloth& cloth : cloths) {
    if (cloth.asleep && box.overlaps(cloth.bounds)) wakeCloth(cloth, state);
  }
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] != 0 && spheres.asleep[k] != 0 && box.overlaps(sphereContactBox(spheres, k, thickest)))
      wakeSphere(spheres, k, state);
  }
}

void wakeReachedBodies(std::span<Cloth> cloths, SpherePool& spheres, SleepState& state, WokenBodies woken) {
  if (state.sleeping == 0) return;
  float largest = 0.0f;
  const float thickest = thickestCloth(cloths);
  const std::uint32_t sleepers = listSpheres(spheres, thickest, true, state, largest);
  if (sleepers > 0) state.grid.build({state.members.data(), sleepers}, state.boxes.data(), cellSizeFor(largest));
  const std::uint32_t sphereNode = state.clothCapacity;
  // Every awake body is a source; each body woken is integrated and then looked around once, from the
  // queue. The sources' boxes are in the grid's cell size; a woken sphere's box has grown by its
  // integration, so it looks at the sleepers one by one, as a cloth does (its bounds may be larger
  // than the cells).
  std::uint32_t queued = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!cloths[c].asleep) state.queue[queued++] = c;
  }
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] != 0 && spheres.asleep[k] == 0) state.queue[queued++] = sphereNode + k;
  }
  const std::uint32_t sources = queued;
  for (std::uint32_t next = 0; next < queued && state.sleeping > 0; ++next) {
    const std::uint32_t node = state.queue[next];
    const bool isCloth = node < sphereNode;
    const Aabb box = isCloth ? cloths[node].bounds : state.boxes[node - sphereNode];
    for (std::uint32_t c = 0; c < cloths.size(); ++c) {
      if (cloths[c].asleep && box.overlaps(cloths[c].bounds)) {
        wakeCloth(cloths[c], state);
        woken.integrate(woken.context, true, c);
        state.queue[queued++] = c;
      }
    }
    if (sleepers == 0) continue;
    auto reach = [&](std::uint32_t k) {
      if (spheres.asleep[k] == 0 || !box.overlaps(state.boxes[k])) return;
      wakeSphere(spheres, k, state);
      woken.integrate(woken.context, false, k);
      state.boxes[k] = sphereContactBox(spheres, k, thickest);
      state.queue[queued++] = sphereNode + k;
    };
    if (isCloth || next >= sources) {
      for (std::uint32_t m = 0; m < sleepers; ++m) reach(state.members[m]);
    } else {
      state.grid.forEachCandidate(box, reach);
    }
  }
}

bool nearMovingCollider(std::span<const Collider> colliders, std::span<const ColliderSubstep> placed, const Aabb& box,
                        float reach) {
  const Vec3 still{};
  for (std::size_t c = 0; c < colliders.size(); ++c) {
    const Collider& collider = colliders[c];
    if (collider.linearVelocity == still && collider.angularVelocity == still) continue;
    if (placed[c].mayReach(box, reach)) return true;
  }
  return false;
}

void updateSleep(std::span<Cloth> cloths, SpherePool& spheres, const SleepSettings& settings, SleepState& state,
                 ThreadPool& pool) {
  const std::uint32_t sphereNode = state.clothCapacity;
  const std::uint32_t most = UINT32_MAX;
  // Still steps of every awake body; whether any has enough to sleep (else no group can).
  bool anyReady = false;
  const float clothLimit = settings.clothSpeed * settings.substepSeconds;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    Cloth& cloth = cloths[c];
    if (cloth.asleep) continue;
    const bool still = state.disturbed[c] == 0 && clothStill(cloth, clothLimit, pool);
    cloth.stillSteps = still ? std::min(most - 1, cloth.stillSteps) + 1 : 0;
    anyReady = anyReady || cloth.stillSteps >= settings.steps;
  }
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] == 0 || spheres.asleep[k] != 0) continue;
    const Vec3 carry{spheres.carryX[k], spheres.carryY[k], spheres.carryZ[k]};
    const Vec3 displacement = spheres.position(k) - spheres.previousPosition(k) + carry;
    const bool still =
        state.disturbed[sphereNode + k] == 0 && length(displacement) < settings.sphereSpeed * settings.substepSeconds;
    spheres.stillSteps[k] = still ? std::min(most - 1, spheres.stillSteps[k]) + 1 : 0;
    anyReady = anyReady || spheres.stillSteps[k] >= settings.steps;
  }
  if (!anyReady) return;

  // The groups of awake bodies that touch.
  float largest = 0.0f;
  const std::uint32_t awake = listSpheres(spheres, thickestCloth(cloths), false, state, largest);
  for (std::uint32_t c = 0; c < cloths.size(); ++c) state.group[c] = c;
  for (std::uint32_t m = 0; m < awake; ++m) state.group[sphereNode + state.members[m]] = sphereNode + state.members[m];
  if (awake > 0) state.grid.build({state.members.data(), awake}, state.boxes.data(), cellSizeFor(largest));
  for (std::uint32_t m = 0; m < awake; ++m) {
    const std::uint32_t a = state.members[m];
    const Aabb& box = state.boxes[a];
    state.grid.forEachCandidate(box, [&](std::uint32_t b) {
      if (b != a && box.overlaps(state.boxes[b])) unite(state.group, sphereNode + a, sphereNode + b);
    });
  }
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (cloths[c].asleep) continue;
    for (std::uint32_t d = c + 1; d < cloths.size(); ++d) {
      if (!cloths[d].asleep && cloths[c].bounds.overlaps(cloths[d].bounds)) unite(state.group, c, d);
    }
    for (std::uint32_t m = 0; m < awake; ++m) {
      const std::uint32_t k = state.members[m];
      if (cloths[c].bounds.overlaps(state.boxes[k])) unite(state.group, c, sphereNode + k);
    }
  }

  // The fewest still steps of each group, then every body of a group that has enough falls asleep.
  for (std::uint32_t c = 0; c < cloths.size(); ++c) state.groupStillSteps[c] = most;
  for (std::uint32_t m = 0; m < awake; ++m) state.groupStillSteps[sphereNode + state.members[m]] = most;
  auto fewest = [&](std::uint32_t node, std::uint32_t steps) {
    std::uint32_t& least = state.groupStillSteps[findGroup(state.group, node)];
    least = std::min(least, steps);
  };
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!cloths[c].asleep) fewest(c, cloths[c].stillSteps);
  }
  for (std::uint32_t m = 0; m < awake; ++m) fewest(sphereNode + state.members[m], spheres.stillSteps[state.members[m]]);
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!cloths[c].asleep && state.groupStillSteps[findGroup(state.group, c)] >= settings.steps)
      sleepCloth(cloths[c], state);
  }
  for (std::uint32_t m = 0; m < awake; ++m) {
    const std::uint32_t k = state.members[m];
    if (state.groupStillSteps[findGroup(state.group, sphereNode + k)] >= settings.steps) sleepSphere(spheres, k, state);
  }
}

}  // namespace drape
