#include "distance_solver.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "distance_simd.h"
#include "wavefront.h"

namespace drape {
namespace {

enum class Kernel { Rigid, SqrtApproximation, Compliant };

// Projects constraints [range.begin, range.end). Each projection moves the two ends by
//   dp_first = +w_first * k * d,  dp_second = -w_second * k * d,  d = x_second - x_first,
// with k chosen by the kernel, so momentum is unchanged (w = inverse mass) and pinned ends stay put.
template <Kernel kernel>
float projectRange(ParticleArrays& p, const ClothTopology& topology, ConstraintRange range, float r,
                   const ConstraintParams& params, float alphaTilde, float* __restrict lambda) {
  float* __restrict x = p.x.data();
  float* __restrict y = p.y.data();
  float* __restrict z = p.z.data();
  const float* __restrict w = p.inverseMass.data();
  const std::uint32_t* __restrict first = topology.first.data();
  const std::uint32_t* __restrict second = topology.second.data();
  const float stiffness = params.stiffness;
  float maxViolation = 0.0f;

  for (std::uint32_t c = range.begin; c < range.end; ++c) {
    const std::uint32_t a = first[c];
    const std::uint32_t b = second[c];
    const float dx = x[b] - x[a];
    const float dy = y[b] - y[a];
    const float dz = z[b] - z[a];
    const float wa = w[a];
    const float wb = w[b];
    const float wSum = wa + wb;
    const float lengthSq = dx * dx + dy * dy + dz * dz;
    float k = 0.0f;

    if constexpr (kernel == Kernel::SqrtApproximation) {
      // Jakobsen: f = r^2 / (l^2 + r^2) - 1/2 ~ (r - l) / 2l, exact at l = r.
      if (wSum <= 0.0f) continue;
      const float rSq = r * r;
      const float f = rSq / (lengthSq + rSq) - 0.5f;
      maxViolation = std::max(maxViolation, std::fabs(2.0f * f));
      k = -2.0f * f * stiffness / wSum;
    } else {
      const float len = std::sqrt(lengthSq);
      const float denominator = len * wSum;
      if (denominator <= 0.0f) continue;  // both ends pinned, or coincident ends: no direction
      const float violation = len - r;
      maxViolation = std::max(maxViolation, std::fabs(violation) / len);
      const float deltaLambda = (-violation - alphaTilde * lambda[c]) / (wSum + alphaTilde) * stiffness;
      lambda[c] += deltaLambda;
      k = -deltaLambda / len;
    }
    x[a] += wa * k * dx;
    y[a] += wa * k * dy;
    z[a] += wa * k * dz;
    x[b] -= wb * k * dx;
    y[b] -= wb * k * dy;
    z[b] -= wb * k * dz;
  }
  return maxViolation;
}

// The runs [runs, runs + count), one constraint after another with a scalar kernel; returns the
// largest violation.
template <Kernel kernel>
float projectRunsScalar(ParticleArrays& p, const ClothTopology& topology, const ConstraintRun* runs,
                        std::uint32_t count, float rest, const ConstraintParams& params, float alphaTilde,
                        float* lambda) {
  float maxViolation = 0.0f;
  for (std::uint32_t r = 0; r < count; ++r) {
    const ConstraintRange range{runs[r].begin, runs[r].begin + runs[r].count};
    maxViolation = std::max(maxViolation, projectRange<kernel>(p, topology, range, rest, params, alphaTilde, lambda));
  }
  return maxViolation;
}

// Tethers of particles [begin, end), one per particle. An anchor is pinned, so only the particle
// moves.
float projectTethers(const TetherArrays& t, std::uint32_t begin, std::uint32_t end) {
  float overshoot = 0.0f;
  for (std::uint32_t k = begin; k < end; ++k) {
    const float dx = t.x[k] - t.anchorX[k], dy = t.y[k] - t.anchorY[k], dz = t.z[k] - t.anchorZ[k];
    const float distanceSq = dx * dx + dy * dy + dz * dz;
    const float limit = t.length[k];
    // Unilateral: only a particle beyond reach is moved, and not one held by a drag (mass 0).
    if (!(distanceSq > limit * limit) || t.inverseMass[k] == 0.0f) continue;
    const float distance = std::sqrt(distanceSq);
    const float pull = (distance - limit) / distance;
    overshoot = std::max(overshoot, pull);
    t.x[k] -= dx * pull;
    t.y[k] -= dy * pull;
    t.z[k] -= dz * pull;
  }
  return overshoot;
}

// The tethers of particles [begin, end): as many as fit in vectors, then the rest one by one (the
// two round identically, so where the vectors end does not change the result).
void projectTetherRange(Cloth& cloth, std::uint32_t begin, std::uint32_t end) {
  ParticleArrays& p = cloth.particles;
  const TetherArrays arrays{p.x.data() + begin,           p.y.data() + begin,
                            p.z.data() + begin,           p.inverseMass.data() + begin,
                            cloth.anchorX.data() + begin, cloth.anchorY.data() + begin,
                            cloth.anchorZ.data() + begin, cloth.topology->tetherLength.data() + begin};
  float overshoot = 0.0f;
  const std::uint32_t left = projectTethersSimd(arrays, end - begin, overshoot);
  projectTethers(arrays, left, end - begin);
}

// How each constraint family is projected this sweep.
struct FamilySetup {
  Kernel kernel = Kernel::Rigid;
  RigidArrays rigid{};
  float alphaTilde = 0.0f;  // compliance / dt^2
};

}  // namespace

float solveClothConstraints(Cloth& cloth, float dt, bool sqrtApproximation, ThreadPool& pool) {
  const ClothTopology& topology = *cloth.topology;
  ParticleArrays& p = cloth.particles;
  const auto batches = static_cast<std::uint32_t>(topology.batches.size());
  const bool tethered = topology.tetherAnchor.size() > 0;
  const std::uint32_t stages = batches + (tethered ? 1 : 0);
  if (stages == 0) return 0.0f;

  std::array<FamilySetup, kConstraintKindCount> families;
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    const ConstraintParams& params = cloth.params[kind];
    FamilySetup& family = families[kind];
    family.kernel = params.compliance > 0.0f ? Kernel::Compliant
                    : sqrtApproximation      ? Kernel::SqrtApproximation
                                             : Kernel::Rigid;
    family.alphaTilde = params.compliance / (dt * dt);
    family.rigid = {p.x.data(),           p.y.data(),          p.z.data(),           p.inverseMass.data(),
                    topology.first.data(), topology.second.data(), 0.0f, params.stiffness};
  }

  const auto particles = static_cast<std::uint32_t>(p.size());
  const auto tileParticles = static_cast<std::uint32_t>(topology.tileRows * topology.resolutionU);
  // Stage k < batches is batch k; the last stage is the tethers. Returns the largest relative
  // violation of a distance constraint met (a tether's overshoot is not a violation: it is only ever
  // pulled back, never pushed out).
  auto stage = [&](std::uint32_t k, std::uint32_t tile) -> float {
    if (k == batches) {
      const std::uint32_t begin = tile * tileParticles;
      projectTetherRange(cloth, begin, std::min(particles, begin + tileParticles));
      return 0.0f;
    }
    const std::uint32_t* tileRuns = topology.tileRuns.data() + k * topology.tileCount + tile;
    const ConstraintRun* runs = topology.runs.data() + tileRuns[0];
    const std::uint32_t count = tileRuns[1] - tileRuns[0];
    if (count == 0) return 0.0f;
    const int kind = topology.batchKinds[k];
    const FamilySetup& family = families[kind];
    const float rest = topology.batchRest[k];
    switch (family.kernel) {
      case Kernel::Compliant:
        return projectRunsScalar<Kernel::Compliant>(p, topology, runs, count, rest, cloth.params[kind],
                                                    family.alphaTilde, cloth.lambda.data());
      case Kernel::SqrtApproximation:
        return projectRunsScalar<Kernel::SqrtApproximation>(p, topology, runs, count, rest, cloth.params[kind], 0.0f,
                                                            nullptr);
      case Kernel::Rigid:
        break;
    }
    RigidArrays rigid = family.rigid;
    rigid.rest = rest;
    return projectRigidRuns(rigid, runs, count);  // the SIMD level's own loop over the runs
  };

  const int workers = worthSplitting(particles, pool)
                          ? std::min(pool.size(), static_cast<int>(std::min<std::uint32_t>(topology.tileCount, kMaxThreads)))
                          : 1;
  if (workers == 1) return sweepRegion(tileRegionOf(topology.tileCount, 0, 1), 0, stages, nullptr, stage);
  SweepProgress progress;
  return parallelMax(pool, true, [&](int worker, int) {
    if (worker >= workers) return 0.0f;
    return sweepRegion(tileRegionOf(topology.tileCount, worker, workers), worker, stages, &progress, stage);
  });
}

void resetMultipliers(Cloth& cloth) { std::fill(cloth.lambda.data(), cloth.lambda.data() + cloth.lambda.size(), 0.0f); }

}  // namespace drape
