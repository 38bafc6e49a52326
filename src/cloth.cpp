#include "cloth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh_topology.h"
#include "tearing.h"
#include "thread_pool.h"

namespace drape {

bool Cloth::isCompliant() const {
  return std::any_of(params.begin(), params.end(), [](const ConstraintParams& p) { return p.compliance > 0.0f; });
}

namespace {

// Whether some family built has a tear threshold.
bool tearsAtAll(const Cloth& cloth) {
  return std::any_of(cloth.params.begin(), cloth.params.end(),
                     [](const ConstraintParams& p) { return p.enabled && p.tears(); });
}

// What makeCloth does alike for grids and meshes once the particles and parameters are set: the
// multipliers, the patch boxes and the tethers' anchors.
void finishCloth(Cloth& cloth) {
  allocateMultipliersIfCompliant(cloth);
  cloth.patchBounds.resize(cloth.topology->patches.size());
  const std::size_t tethers = cloth.topology->tetherAnchor.size();
  cloth.anchorX = AlignedArray<float>(tethers);
  cloth.anchorY = AlignedArray<float>(tethers);
  cloth.anchorZ = AlignedArray<float>(tethers);
  updateTetherAnchors(cloth);
  updateClothBounds(cloth);
  cloth.interleaved = AlignedArray<float>(cloth.topology->interleavedSweep ? 4 * cloth.particles.size() : 0);
}

}  // namespace

Cloth makeCloth(const ClothDef& def) {
  Cloth cloth;
  cloth.topology = std::make_shared<const ClothTopology>(buildGridTopology(def));
  const std::size_t count = static_cast<std::size_t>(def.resolutionU) * def.resolutionV;
  cloth.particles = ParticleArrays(count);
  ParticleArrays& p = cloth.particles;
  const float inverseMass = static_cast<float>(count) / def.mass;
  for (int j = 0; j < def.resolutionV; ++j) {
    for (int i = 0; i < def.resolutionU; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * def.resolutionU + i;
      const Vec3 position = gridPosition(def, i, j);
      p.x[k] = p.previousX[k] = position.x;
      p.y[k] = p.previousY[k] = position.y;
      p.z[k] = p.previousZ[k] = position.z;
      p.inverseMass[k] = inverseMass;
    }
  }
  for (const GridIndex& pin : def.pinned) p.inverseMass[cloth.topology->particleIndex(pin.i, pin.j)] = 0.0f;
  std::copy(p.inverseMass.data(), p.inverseMass.data() + count, p.baseInverseMass.data());
  cloth.pinnedCount = static_cast<std::size_t>(std::count(p.inverseMass.data(), p.inverseMass.data() + count, 0.0f));
  cloth.params = {def.structural, def.shear, def.bend};
  cloth.thickness = def.thickness;
  cloth.friction = def.friction;
  cloth.staticFriction = def.staticFriction < 0.0f ? def.friction : def.staticFriction;
  cloth.selfCollision = def.selfCollision;
  cloth.restSpacingU = def.sizeU / static_cast<float>(def.resolutionU - 1);
  cloth.restSpacingV = def.sizeV / static_cast<float>(def.resolutionV - 1);
  cloth.windPerPressure = def.sizeU * def.sizeV / def.mass;
  const std::vector<float>& rest = cloth.topology->batchRest;
  cloth.spacing = rest.empty() ? std::min(def.sizeU, def.sizeV) : *std::min_element(rest.begin(), rest.end());
  finishCloth(cloth);
  if (tearsAtAll(cloth)) {
    std::vector<Vec3> restPositions(count);
    for (int j = 0; j < def.resolutionV; ++j)
      for (int i = 0; i < def.resolutionU; ++i)
        restPositions[static_cast<std::size_t>(j) * def.resolutionU + i] = gridPosition(def, i, j);
    makeTearing(cloth, std::move(restPositions), true, def.tethers, BendModel::Links);
    cloth.tearing.resolutionU = def.resolutionU;
    cloth.tearing.resolutionV = def.resolutionV;
  }
  return cloth;
}

Cloth makeCloth(const MeshClothDef& def) {
  MeshCloth mesh = buildMeshCloth(def);
  Cloth cloth;
  const std::size_t count = mesh.positions.size();
  cloth.particles = ParticleArrays(count);
  ParticleArrays& p = cloth.particles;
  double mass = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 position = mesh.positions[k];
    p.x[k] = p.previousX[k] = position.x;
    p.y[k] = p.previousY[k] = position.y;
    p.z[k] = p.previousZ[k] = position.z;
    p.inverseMass[k] = mesh.pinned[k] ? 0.0f : 1.0f / mesh.mass[k];
    mass += mesh.mass[k];
  }
  std::copy(p.inverseMass.data(), p.inverseMass.data() + count, p.baseInverseMass.data());
  cloth.pinnedCount = static_cast<std::size_t>(std::count(p.inverseMass.data(), p.inverseMass.data() + count, 0.0f));
  cloth.params = {def.structural, def.shear, def.bend};
  cloth.thickness = def.thickness;
  cloth.friction = def.friction;
  cloth.staticFriction = def.staticFriction < 0.0f ? def.friction : def.staticFriction;
  cloth.selfCollision = def.selfCollision;
  cloth.restPosition = mesh.positions;
  cloth.windPerPressure = static_cast<float>(mesh.area / mass);
  const AlignedArray<float>& rest = mesh.topology.restLength;
  cloth.spacing = rest.size() > 0 ? *std::min_element(rest.data(), rest.data() + rest.size())
                                  : static_cast<float>(std::sqrt(mesh.area / static_cast<double>(count)));
  cloth.topology = std::make_shared<const ClothTopology>(std::move(mesh.topology));
  finishCloth(cloth);
  if (tearsAtAll(cloth)) makeTearing(cloth, std::move(mesh.positions), false, def.tethers, def.bendModel);
  return cloth;
}

void setInterleavedSweep(Cloth& cloth, bool interleaved) {
  auto topology = std::make_shared<ClothTopology>(*cloth.topology);
  topology->interleavedSweep = interleaved;
  cloth.topology = std::move(topology);
  cloth.interleaved = AlignedArray<float>(interleaved ? 4 * cloth.particles.size() : 0);
}

Vec3 restPositionOf(const Cloth& cloth, std::uint32_t k) {
  if (cloth.tearing.isOn()) return cloth.tearing.rest[k];  // a split copy lies where its original does
  if (!cloth.topology->isGrid()) return cloth.restPosition[k];
  const auto u = static_cast<std::uint32_t>(cloth.topology->resolutionU);
  return {static_cast<float>(k % u) * cloth.restSpacingU, static_cast<float>(k / u) * cloth.restSpacingV, 0.0f};
}

void updateTetherAnchors(Cloth& cloth) {
  const ParticleArrays& p = cloth.particles;
  const AlignedArray<std::uint32_t>& anchor = cloth.topology->tetherAnchor;
  for (std::size_t k = 0; k < anchor.size(); ++k) {
    cloth.anchorX[k] = p.x[anchor[k]];
    cloth.anchorY[k] = p.y[anchor[k]];
    cloth.anchorZ[k] = p.z[anchor[k]];
  }
}

namespace {

// Smallest and largest of a[begin, end) and b[begin, end), folded into low and high. Plain loops of
// min and max, which the compiler vectorises (this file is built with -ffinite-math-only
// -fno-signed-zeros, under which min and max reductions may be reordered; positions are finite
// here, and a non-finite state is caught by the step's own check).
void growRange(const float* __restrict a, const float* __restrict b, std::size_t begin, std::size_t end, float& low,
               float& high) {
  float lo = low, hi = high;
  for (std::size_t k = begin; k < end; ++k) {
    lo = std::min(lo, std::min(a[k], b[k]));
    hi = std::max(hi, std::max(a[k], b[k]));
  }
  low = lo;
  high = hi;
}

// Grows box by the current and previous positions of particles [begin, end).
void growBounds(const ParticleArrays& p, std::size_t begin, std::size_t end, Aabb& box) {
  growRange(p.x.data(), p.previousX.data(), begin, end, box.min.x, box.max.x);
  growRange(p.y.data(), p.previousY.data(), begin, end, box.min.y, box.max.y);
  growRange(p.z.data(), p.previousZ.data(), begin, end, box.min.z, box.max.z);
}

// Grows box by the current and previous positions of the particles listed in [first, last).
void growBounds(const ParticleArrays& p, const std::uint32_t* first, const std::uint32_t* last, Aabb& box) {
  for (const std::uint32_t* k = first; k != last; ++k) {
    box.min = {std::min(box.min.x, std::min(p.x[*k], p.previousX[*k])),
               std::min(box.min.y, std::min(p.y[*k], p.previousY[*k])),
               std::min(box.min.z, std::min(p.z[*k], p.previousZ[*k]))};
    box.max = {std::max(box.max.x, std::max(p.x[*k], p.previousX[*k])),
               std::max(box.max.y, std::max(p.y[*k], p.previousY[*k])),
               std::max(box.max.z, std::max(p.z[*k], p.previousZ[*k]))};
  }
}

constexpr float kHuge = std::numeric_limits<float>::max();
constexpr Aabb kEmptyBox{{kHuge, kHuge, kHuge}, {-kHuge, -kHuge, -kHuge}};

}  // namespace

bool splitsNow(const Cloth& cloth, const ThreadPool& pool) {
  return worthSplitting(cloth.particles.size(), pool) && cloth.splitGovernor.splitting();
}

void updateClothBounds(Cloth& cloth, ThreadPool* pool) {
  const ClothTopology& topology = *cloth.topology;
  const auto nu = static_cast<std::size_t>(topology.resolutionU);
  const auto patches = static_cast<std::uint32_t>(topology.patches.size());
  auto boundPatches = [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t k = begin; k < end; ++k) {
      const ClothPatch& patch = topology.patches[k];
      Aabb box = kEmptyBox;
      if (topology.isGrid()) {
        // A patch of cells [u0, u1) touches particle columns u0 .. u1 inclusive, rows likewise.
        for (int j = patch.cellV0; j <= patch.cellV1; ++j) {
          const std::size_t row = static_cast<std::size_t>(j) * nu;
          growBounds(cloth.particles, row + patch.cellU0, row + patch.cellU1 + 1, box);
        }
      } else {
        growBounds(cloth.particles, topology.patchCorners.data() + patch.cornerBegin,
                   topology.patchCorners.data() + patch.cornerEnd, box);
      }
      cloth.patchBounds[k] = box;
    }
    return 0.0f;
  };
  // Each patch's box is its own, so any split of the patches gives the same boxes.
  if (pool != nullptr) {
    parallelMax(*pool, splitsNow(cloth, *pool), [&](int worker, int workers) {
      const Share share = shareOf(patches, worker, workers, 1);
      return boundPatches(share.begin, share.end);
    });
  } else {
    boundPatches(0, patches);
  }
  cloth.bounds = kEmptyBox;
  for (const Aabb& box : cloth.patchBounds) {
    cloth.bounds.min = {std::min(cloth.bounds.min.x, box.min.x), std::min(cloth.bounds.min.y, box.min.y),
                        std::min(cloth.bounds.min.z, box.min.z)};
    cloth.bounds.max = {std::max(cloth.bounds.max.x, box.max.x), std::max(cloth.bounds.max.y, box.max.y),
                        std::max(cloth.bounds.max.z, box.max.z)};
  }
}

namespace {

template <class Array>
std::size_t bytesOf(const Array& array) {
  return array.size() * sizeof(array.data()[0]);
}

}  // namespace

void allocateMultipliersIfCompliant(Cloth& cloth) {
  if (cloth.isCompliant() && cloth.lambda.size() == 0)
    cloth.lambda = AlignedArray<float>(cloth.topology->constraintCount() + cloth.topology->hingeCount());
}

std::size_t clothMemoryBytes(const Cloth& cloth) {
  const ParticleArrays& p = cloth.particles;
  const ClothTopology& t = *cloth.topology;
  std::size_t bytes = 0;
  for (const AlignedArray<float>* array :
       {&p.x, &p.y, &p.z, &p.previousX, &p.previousY, &p.previousZ, &p.carryX, &p.carryY, &p.carryZ, &p.inverseMass,
        &p.baseInverseMass, &cloth.lambda, &cloth.anchorX, &cloth.anchorY, &cloth.anchorZ, &t.tetherLength,
        &cloth.interleaved})
    bytes += bytesOf(*array);
  const ClothAirflow& air = cloth.airflow;
  bytes += bytesOf(air.triangleStart) + bytesOf(air.triangleOf) + bytesOf(air.forceX) + bytesOf(air.forceY) +
           bytesOf(air.forceZ) + bytesOf(air.accelerationX) + bytesOf(air.accelerationY) + bytesOf(air.accelerationZ);
  bytes += bytesOf(t.first) + bytesOf(t.second) + bytesOf(t.triangles) + bytesOf(t.tetherAnchor);
  bytes += bytesOf(t.batches) + bytesOf(t.runs) + bytesOf(t.tileRuns) + bytesOf(t.batchKinds) + bytesOf(t.batchRest) +
           bytesOf(t.patches) + bytesOf(cloth.patchBounds) + bytesOf(t.restLength) + bytesOf(t.tileStart) +
           bytesOf(t.patchCorners) + bytesOf(t.linkStart) + bytesOf(t.linkOther) + bytesOf(t.linkRest) +
           bytesOf(t.linkKind) + bytesOf(t.vertexParticle) + bytesOf(t.hingeCorners) + bytesOf(t.hingeRest) +
           bytesOf(t.hingeTiles) + bytesOf(cloth.colliderContacts.contacts) + cloth.restPosition.size() * sizeof(Vec3);
  const ClothTearing& tearing = cloth.tearing;
  bytes += bytesOf(tearing.rest) + bytesOf(tearing.original) + bytesOf(tearing.originalTriangle) +
           tearing.torn.capacity() * sizeof(std::uint32_t);
  return bytes;
}

}  // namespace drape
