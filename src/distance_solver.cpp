#include "distance_solver.h"

#include <algorithm>
#include <cmath>

#include "distance_simd.h"

namespace drape {
namespace {

enum class Kernel { Rigid, SqrtApproximation, Compliant };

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
      if constexpr (kernel == Kernel::Rigid) {
        // One division gives both 1/l (for the violation measure) and 1/(l * wSum) (for k).
        const float reciprocal = 1.0f / denominator;
        maxViolation = std::max(maxViolation, std::fabs(violation) * wSum * reciprocal);
        k = violation * stiffness * reciprocal;
      } else {
        maxViolation = std::max(maxViolation, std::fabs(violation) / len);
        const float deltaLambda = (-violation - alphaTilde * lambda[c]) / (wSum + alphaTilde) * stiffness;
        lambda[c] += deltaLambda;
        k = -deltaLambda / len;
      }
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

// Rigid links, run by run: as much of each run as the SIMD level takes in vectors, then the rest one
// by one.
float projectRigidRange(ParticleArrays& p, const ClothTopology& topology, ConstraintRange range,
                        const ConstraintParams& params) {
  const RigidArrays arrays{p.x.data(),          p.y.data(),           p.z.data(),           p.inverseMass.data(),
                           topology.first.data(), topology.second.data(), topology.rest.data(), params.stiffness};
  float maxViolation = 0.0f;
  for (const ConstraintRun& run : topology.runs) {
    if (run.begin < range.begin || run.begin >= range.end) continue;
    const std::uint32_t left = projectRigidRunSimd(arrays, run, maxViolation);
    const std::uint32_t end = run.begin + run.count;
    if (left < end) {
      maxViolation =
          std::max(maxViolation, projectRange<Kernel::Rigid>(p, topology, {left, end}, params, 0.0f, nullptr));
    }
  }
  return maxViolation;
}

}  // namespace

float solveDistanceConstraints(Cloth& cloth, float dt, bool sqrtApproximation) {
  const ClothTopology& topology = *cloth.topology;
  float maxViolation = 0.0f;
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    const ConstraintRange range = topology.ranges[kind];
    if (range.size() == 0) continue;
    const ConstraintParams& params = cloth.params[kind];
    float violation = 0.0f;
    if (params.compliance > 0.0f) {
      const float alphaTilde = params.compliance / (dt * dt);
      violation = projectRange<Kernel::Compliant>(cloth.particles, topology, range, params, alphaTilde,
                                                  cloth.lambda.data());
    } else if (sqrtApproximation) {
      violation = projectRange<Kernel::SqrtApproximation>(cloth.particles, topology, range, params, 0.0f, nullptr);
    } else {
      violation = projectRigidRange(cloth.particles, topology, range, params);
    }
    maxViolation = std::max(maxViolation, violation);
  }
  return maxViolation;
}

float solveTethers(Cloth& cloth) {
  const ClothTopology& topology = *cloth.topology;
  ParticleArrays& p = cloth.particles;
  float* __restrict x = p.x.data();
  float* __restrict y = p.y.data();
  float* __restrict z = p.z.data();
  const float* __restrict w = p.inverseMass.data();
  float overshoot = 0.0f;
  for (std::size_t t = 0; t < topology.tetherParticle.size(); ++t) {
    const std::uint32_t k = topology.tetherParticle[t];
    const std::uint32_t a = topology.tetherAnchor[t];
    const float dx = x[k] - x[a], dy = y[k] - y[a], dz = z[k] - z[a];
    const float distanceSq = dx * dx + dy * dy + dz * dz;
    const float limit = topology.tetherLength[t];
    // Unilateral: only a particle beyond reach is moved, and not one held by a drag (mass 0).
    if (distanceSq <= limit * limit || w[k] == 0.0f) continue;
    const float distance = std::sqrt(distanceSq);
    const float pull = (distance - limit) / distance;
    overshoot = std::max(overshoot, pull);
    x[k] -= dx * pull;
    y[k] -= dy * pull;
    z[k] -= dz * pull;
  }
  return overshoot;
}

void resetMultipliers(Cloth& cloth) { std::fill(cloth.lambda.data(), cloth.lambda.data() + cloth.lambda.size(), 0.0f); }

}  // namespace drape
