#include "distance_solver.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "dihedral_bend.h"
#include "distance_simd.h"
#include "interleaved_simd.h"
#include "tether_lens.h"
#include "wavefront.h"

namespace drape {
namespace {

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

// The tethers of particles [begin, end). Two layers (a particle tethered to two groups of pins) are
// projected together, onto the lens where both allow the particle to be (tether_lens.h); one layer
// as many as fit in vectors, then the rest one by one (the two round identically, so where the
// vectors end does not change the result).
void projectTetherRange(Cloth& cloth, std::uint32_t begin, std::uint32_t end) {
  ParticleArrays& p = cloth.particles;
  const ClothTopology& topology = *cloth.topology;
  const auto particles = static_cast<std::uint32_t>(p.size());
  if (topology.tetherLayers == 2) {
    const std::uint32_t b = particles + begin;  // the second layer's entry of particle begin
    const LensArrays lens{p.x.data() + begin,           p.y.data() + begin,
                          p.z.data() + begin,           p.inverseMass.data() + begin,
                          cloth.anchorX.data() + begin, cloth.anchorY.data() + begin,
                          cloth.anchorZ.data() + begin, topology.tetherLength.data() + begin,
                          cloth.anchorX.data() + b,     cloth.anchorY.data() + b,
                          cloth.anchorZ.data() + b,     topology.tetherLength.data() + b};
    const std::uint32_t left = projectLensesSimd(lens, end - begin);
    projectLensesScalar(lens, left, end - begin);
    return;
  }
  for (int layer = 0; layer < topology.tetherLayers; ++layer) {
    const std::uint32_t entry = static_cast<std::uint32_t>(layer) * particles + begin;
    const TetherArrays arrays{p.x.data() + begin,           p.y.data() + begin,
                              p.z.data() + begin,           p.inverseMass.data() + begin,
                              cloth.anchorX.data() + entry, cloth.anchorY.data() + entry,
                              cloth.anchorZ.data() + entry, topology.tetherLength.data() + entry};
    float overshoot = 0.0f;
    const std::uint32_t left = projectTethersSimd(arrays, end - begin, overshoot);
    projectTethers(arrays, left, end - begin);
  }
}

}  // namespace

float solveClothConstraints(Cloth& cloth, float dt, bool sqrtApproximation, ThreadPool& pool) {
  const ClothTopology& topology = *cloth.topology;
  ParticleArrays& p = cloth.particles;
  const auto batches = static_cast<std::uint32_t>(topology.batches.size());
  const bool tethered = topology.tetherAnchor.size() > 0;
  const std::uint32_t hingeBatches = topology.hingeBatches;
  if (batches == 0 && hingeBatches == 0 && !tethered) return 0.0f;
  // A sweep on interleaved particles fills a tile's share before the first batch reaches it and
  // empties it after the last: two more stages, each touching its own tile only, so the wavefront's
  // order (wavefront.h) holds for them as for the batches. Hinge batches (dihedral bending) follow
  // the link batches; a hinge reaches one tile down at most, as a link does.
  const bool interleaved = topology.interleavedSweep;
  const std::uint32_t firstBatch = interleaved ? 1 : 0;
  const std::uint32_t firstHinges = firstBatch + batches;
  const std::uint32_t lastStage = firstHinges + hingeBatches;  // empties the tile (interleaved), then its tethers
  const std::uint32_t stages = lastStage + (tethered || interleaved ? 1 : 0);

  // Each family's law and arrays; a stage fills in its batch's rest length.
  std::array<LinkLaw, kConstraintKindCount> laws{};
  std::array<LinkArrays, kConstraintKindCount> links{};
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    const ConstraintParams& params = cloth.params[kind];
    laws[kind] = params.compliance > 0.0f ? LinkLaw::Compliant
                 : sqrtApproximation      ? LinkLaw::SqrtApproximation
                                          : LinkLaw::Rigid;
    links[kind] = {p.x.data(),
                   p.y.data(),
                   p.z.data(),
                   p.inverseMass.data(),
                   topology.first.data(),
                   topology.second.data(),
                   cloth.lambda.size() > 0 ? cloth.lambda.data() : nullptr,
                   topology.restLength.size() > 0 ? topology.restLength.data() : nullptr,
                   0.0f,
                   params.stiffness,
                   params.compliance / (dt * dt)};
  }

  const ConstraintParams& bend = cloth.params[static_cast<int>(ConstraintKind::Bend)];
  const HingeArrays hinges{p.x.data(),
                           p.y.data(),
                           p.z.data(),
                           p.inverseMass.data(),
                           interleaved ? cloth.interleaved.data() : nullptr,
                           topology.hingeCorners.data(),
                           topology.hingeRest.data(),
                           cloth.lambda.size() > 0 ? cloth.lambda.data() + topology.constraintCount() : nullptr,
                           bend.stiffness,
                           bend.compliance / (dt * dt)};

  const auto particles = static_cast<std::uint32_t>(p.size());
  // The stages, in order: filling the interleaved copy (interleaved sweeps only), the link batches
  // [firstBatch, firstHinges), the hinge batches [firstHinges, lastStage), then lastStage: emptying
  // the copy and the tethers. Returns the largest relative violation of a distance constraint met
  // (a tether's overshoot is not a violation: it is only ever pulled back, never pushed out).
  auto stage = [&](std::uint32_t k, std::uint32_t tile) -> float {
    const std::uint32_t begin = topology.tileStart[tile], end = topology.tileStart[tile + 1];
    if (k < firstBatch) {
      interleaveParticles(p, cloth.interleaved.data(), begin, end);
      return 0.0f;
    }
    if (k == lastStage) {
      if (interleaved) deinterleavePositions(cloth.interleaved.data(), p, begin, end);
      if (tethered) projectTetherRange(cloth, begin, end);
      return 0.0f;
    }
    if (k >= firstHinges) {
      const std::uint32_t* range = topology.hingeTiles.data() + (k - firstHinges) * topology.tileCount + tile;
      projectHinges(hinges, range[0], range[1]);
      return 0.0f;
    }
    const std::uint32_t b = k - firstBatch;
    const std::uint32_t* tileRuns = topology.tileRuns.data() + b * topology.tileCount + tile;
    const ConstraintRun* runs = topology.runs.data() + tileRuns[0];
    const std::uint32_t count = tileRuns[1] - tileRuns[0];
    if (count == 0) return 0.0f;
    const int kind = topology.batchKinds[b];
    LinkArrays batch = links[kind];
    if (interleaved) {
      // The tile's runs are consecutive constraints of the batch: one range, whatever their strides.
      const ConstraintRun& last = runs[count - 1];
      return projectInterleavedLinks(batch, cloth.interleaved.data(), laws[kind], runs[0].begin,
                                     last.begin + last.count);
    }
    if (batch.restOf == nullptr) batch.rest = topology.batchRest[b];
    return projectLinkRuns(batch, laws[kind], runs, count);
  };

  // The sweep on `workers` threads (1: on the calling thread alone).
  auto sweep = [&](int workers) -> float {
    if (workers == 1) return sweepRegion(tileRegionOf(topology.tileCount, 0, 1), 0, stages, nullptr, stage);
    SweepProgress progress;
    return parallelMax(pool, true, [&](int worker, int) {
      if (worker >= workers) return 0.0f;
      return sweepRegion(tileRegionOf(topology.tileCount, worker, workers), worker, stages, &progress, stage);
    });
  };
  if (!worthSplitting(particles, pool)) return sweep(1);
  // A cloth large enough to split: split or not as its governor finds faster, and timed for it.
  const int workers =
      splitsNow(cloth, pool)
          ? std::min(pool.size(), static_cast<int>(std::min<std::uint32_t>(topology.tileCount, kMaxThreads)))
          : 1;
  const auto start = std::chrono::steady_clock::now();
  const float largest = sweep(workers);
  cloth.splitGovernor.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return largest;
}

void resetMultipliers(Cloth& cloth) { std::fill(cloth.lambda.data(), cloth.lambda.data() + cloth.lambda.size(), 0.0f); }

}  // namespace drape
