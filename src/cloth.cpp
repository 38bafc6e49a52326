#include "cloth.h"

#include <algorithm>
#include <limits>

namespace drape {

bool Cloth::isCompliant() const {
  return std::any_of(params.begin(), params.end(), [](const ConstraintParams& p) { return p.compliance > 0.0f; });
}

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
  cloth.params = {def.structural, def.shear, def.bend};
  cloth.lambda = AlignedArray<float>(cloth.topology->constraintCount());
  cloth.thickness = def.thickness;
  cloth.windPerPressure = def.sizeU * def.sizeV / def.mass;
  cloth.patchBounds.resize(cloth.topology->patches.size());
  updateClothBounds(cloth);
  return cloth;
}

namespace {

// Grows box by the current and previous positions of particles [begin, end).
void growBounds(const ParticleArrays& p, std::size_t begin, std::size_t end, Aabb& box) {
  for (std::size_t k = begin; k < end; ++k) {
    box.min.x = std::min({box.min.x, p.x[k], p.previousX[k]});
    box.min.y = std::min({box.min.y, p.y[k], p.previousY[k]});
    box.min.z = std::min({box.min.z, p.z[k], p.previousZ[k]});
    box.max.x = std::max({box.max.x, p.x[k], p.previousX[k]});
    box.max.y = std::max({box.max.y, p.y[k], p.previousY[k]});
    box.max.z = std::max({box.max.z, p.z[k], p.previousZ[k]});
  }
}

constexpr float kHuge = std::numeric_limits<float>::max();
constexpr Aabb kEmptyBox{{kHuge, kHuge, kHuge}, {-kHuge, -kHuge, -kHuge}};

}  // namespace

void updateClothBounds(Cloth& cloth) {
  const ClothTopology& topology = *cloth.topology;
  const auto nu = static_cast<std::size_t>(topology.resolutionU);
  cloth.bounds = kEmptyBox;
  for (std::size_t k = 0; k < topology.patches.size(); ++k) {
    const ClothPatch& patch = topology.patches[k];
    Aabb box = kEmptyBox;
    // A patch of cells [u0, u1) touches particle columns u0 .. u1 inclusive, rows likewise.
    for (int j = patch.cellV0; j <= patch.cellV1; ++j) {
      const std::size_t row = static_cast<std::size_t>(j) * nu;
      growBounds(cloth.particles, row + patch.cellU0, row + patch.cellU1 + 1, box);
    }
    cloth.patchBounds[k] = box;
    cloth.bounds.min = {std::min(cloth.bounds.min.x, box.min.x), std::min(cloth.bounds.min.y, box.min.y),
                        std::min(cloth.bounds.min.z, box.min.z)};
    cloth.bounds.max = {std::max(cloth.bounds.max.x, box.max.x), std::max(cloth.bounds.max.y, box.max.y),
                        std::max(cloth.bounds.max.z, box.max.z)};
  }
}

}  // namespace drape
