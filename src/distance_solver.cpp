#include "distance_solver.h"

#include <algorithm>
#include <cmath>

#include "distance_simd.h"

namespace drape {
namespace {

enum class Kernel { SqrtApproximation, Compliant };

// Projects constraints [range.begin, range.end). Each projection moves the two ends by
//   dp_first = +w_first * k * d,  dp_second = -w_second * k * d,  d = x_second - x_first,
// with k chosen by the kernel, so momentum is unchanged (w = inverse mass) and pinned ends stay put.
template <Kernel kernel>
float projectRange(ParticleArrays& p, const ClothTopology& topology, ConstraintRange range,
                   const ConstraintParams& params, float alphaTilde, float* __restrict lambda) {
  float* __restrict x = p.x.data();
  float* __restrict y = p.y.data();
  float* __restrict z = p.z.data();
  const float* __restrict w = p.inverseMass.data();
  const std::uint32_t* __restrict first = topology.first.data();
  const std::uint32_t* __restrict second = topology.second.data();
  const float* __restrict rest = topology.rest.data();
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
    const float r = rest[c];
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

// The runs [runs, runs + count) whose first particle lies in [firstParticle, endParticle), one
// constraint after another with a scalar kernel; returns the largest violation.
template <Kernel kernel>
float projectRunsScalar(ParticleArrays& p, const ClothTopology& topology, const ConstraintRun* runs,
                        std::uint32_t count, std::uint32_t firstParticle, std::uint32_t endParticle,
                        const ConstraintParams& params, float alphaTilde, float* lambda) {
  float maxViolation = 0.0f;
  for (std::uint32_t r = 0; r < count; ++r) {
    const ConstraintRun& run = runs[r];
    if (run.first < firstParticle || run.first >= endParticle) continue;
    maxViolation = std::max(maxViolation, projectRange<kernel>(p, topology, {run.begin, run.begin + run.count}, params,
                                                               alphaTilde, lambda));
  }
  return maxViolation;
}

// Projects one batch with projectRuns(runs, count, firstParticle, endParticle), which projects the
// batch's runs that start in that range of particles and returns the largest violation. Split
// between threads by where a run starts: thread t takes the runs whose first particle lies in its
// share of the particles. Every batch is split by the same shares, so each thread keeps working on the
// same part of the cloth and its particles stay in that core's cache (splitting by constraint order
// would move half the cloth between the cores at every batch). Any split gives the same result: a
// batch's constraints share no particle, and a run is always projected whole by one thread.
template <class ProjectRuns>
float projectBatch(const Cloth& cloth, std::uint32_t batch, ThreadPool& pool, ProjectRuns&& projectRuns) {
  const ClothTopology& topology = *cloth.topology;
  const ConstraintRun* runs = topology.runs.data() + topology.batchRuns[batch];
  const std::uint32_t count = topology.batchRuns[batch + 1] - topology.batchRuns[batch];
  const auto particles = static_cast<std::uint32_t>(cloth.particles.size());
  return parallelMax(pool, worthSplitting(particles, pool), [&](int worker, int workers) {
    const Share mine = workers > 1 ? shareOf(particles, worker, workers, kParticleAlign) : Share{0, particles};
    return projectRuns(runs, count, mine.begin, mine.end);
  });
}

}  // namespace

float solveDistanceConstraints(Cloth& cloth, float dt, bool sqrtApproximation, ThreadPool& pool) {
  const ClothTopology& topology = *cloth.topology;
  ParticleArrays& p = cloth.particles;
  float maxViolation = 0.0f;
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    const ConstraintRange range = topology.ranges[kind];
    if (range.size() == 0) continue;
    const ConstraintParams& params = cloth.params[kind];
    const float alphaTilde = params.compliance / (dt * dt);
    const RigidArrays rigid{p.x.data(),
                            p.y.data(),
                            p.z.data(),
                            p.inverseMass.data(),
                            topology.first.data(),
                            topology.second.data(),
                            topology.rest.data(),
                            params.stiffness};
    // A kind's constraints are its batches, one after another.
    for (std::uint32_t b = 0; b < topology.batches.size(); ++b) {
      const ConstraintRange batch = topology.batches[b];
      if (batch.begin < range.begin || batch.begin >= range.end) continue;
      float violation = 0.0f;
      if (params.compliance > 0.0f) {
        violation =
            projectBatch(cloth, b, pool,
                         [&](const ConstraintRun* runs, std::uint32_t count, std::uint32_t first, std::uint32_t end) {
                           return projectRunsScalar<Kernel::Compliant>(p, topology, runs, count, first, end, params,
                                                                       alphaTilde, cloth.lambda.data());
                         });
      } else if (sqrtApproximation) {
        violation =
            projectBatch(cloth, b, pool,
                         [&](const ConstraintRun* runs, std::uint32_t count, std::uint32_t first, std::uint32_t end) {
                           return projectRunsScalar<Kernel::SqrtApproximation>(p, topology, runs, count, first, end,
                                                                               params, 0.0f, nullptr);
                         });
      } else {
        // The SIMD level's own loop over the runs: the level is chosen once per batch, not per run.
        violation = projectBatch(cloth, b, pool,
                                 [&](const ConstraintRun* runs, std::uint32_t count, std::uint32_t first,
                                     std::uint32_t end) { return projectRigidRuns(rigid, runs, count, first, end); });
      }
      maxViolation = std::max(maxViolation, violation);
    }
  }
  return maxViolation;
}

namespace {

// Tethers [begin, end), one per particle. An anchor is pinned, so only the particle moves.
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

}  // namespace

float solveTethers(Cloth& cloth, ThreadPool& pool) {
  const ClothTopology& topology = *cloth.topology;
  const auto count = static_cast<std::uint32_t>(topology.tetherAnchor.size());
  if (count == 0) return 0.0f;
  ParticleArrays& p = cloth.particles;
  // Shares start at multiples of 16 particles, so each share's vectors are aligned as the whole
  // array's are. The vector and scalar kernels round identically, so where a share's vectors end
  // does not change the result.
  return parallelMaxOverRange(pool, worthSplitting(count, pool), count, [&](std::uint32_t begin, std::uint32_t end) {
    const TetherArrays arrays{p.x.data() + begin,           p.y.data() + begin,
                              p.z.data() + begin,           p.inverseMass.data() + begin,
                              cloth.anchorX.data() + begin, cloth.anchorY.data() + begin,
                              cloth.anchorZ.data() + begin, topology.tetherLength.data() + begin};
    float overshoot = 0.0f;
    const std::uint32_t left = projectTethersSimd(arrays, end - begin, overshoot);
    return std::max(overshoot, projectTethers(arrays, left, end - begin));
  });
}

void resetMultipliers(Cloth& cloth) { std::fill(cloth.lambda.data(), cloth.lambda.data() + cloth.lambda.size(), 0.0f); }

}  // namespace drape
