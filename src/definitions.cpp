#include <algorithm>
#include <cmath>

#include "drape/assert.h"
#include "drape/cloth_def.h"
#include "drape/limits.h"
#include "drape/mesh_cloth_def.h"
#include "drape/projectile.h"
#include "drape/world_def.h"
#include "mesh_topology.h"

namespace drape {
namespace {

bool isPositiveFinite(float v) { return std::isfinite(v) && v > 0.0f; }
// Written so that NaN fails: every comparison with NaN is false.
bool isWithin(float v, float low, float high) { return v >= low && v <= high; }
bool isMass(float v) { return isWithin(v, kMinMass, kMaxMass); }

const char* checkAirDef(const AirDef& air) {
  if (!isFinite(air.wind) || !(length(air.wind) <= kMaxSpeed))
    return "air.wind must be a velocity of at most kMaxSpeed";
  if (!isWithin(air.density, 0.0f, kMaxAirDensity)) return "air.density must be from 0 to kMaxAirDensity";
  if (!isWithin(air.dragCoefficient, 0.0f, kMaxAeroCoefficient))
    return "air.dragCoefficient must be from 0 to kMaxAeroCoefficient";
  if (!isWithin(air.liftCoefficient, 0.0f, kMaxAeroCoefficient))
    return "air.liftCoefficient must be from 0 to kMaxAeroCoefficient";
  if (!isWithin(air.gust.amplitude, 0.0f, kMaxGustAmplitude))
    return "air.gust.amplitude must be from 0 to kMaxGustAmplitude";
  if (!isWithin(air.gust.lengthScale, kMinGustScale, kMaxGustScale))
    return "air.gust.lengthScale must be from kMinGustScale to kMaxGustScale";
  if (!isWithin(air.gust.period, kMinGustScale, kMaxGustScale))
    return "air.gust.period must be from kMinGustScale to kMaxGustScale";
  return "";
}

}  // namespace

const char* checkConstraintParams(const ConstraintParams& params) {
  if (!(params.stiffness > 0.0f && params.stiffness <= 1.0f)) return "stiffness must be in (0, 1]";
  if (!isWithin(params.compliance, 0.0f, kMaxCompliance)) return "compliance must be from 0 to kMaxCompliance";
  if (!isWithin(params.tearStrain, 0.0f, kMaxTearStrain)) return "tearStrain must be from 0 to kMaxTearStrain";
  if (!(std::isfinite(params.tearForce) && params.tearForce >= 0.0f)) return "tearForce must be finite and >= 0";
  // A rigid link has no force to measure (its multiplier is not kept).
  if (params.tearForce > 0.0f && !(params.compliance > 0.0f)) return "tearForce needs compliance > 0";
  return "";
}

std::vector<GridIndex> pinnedParticles(PinPattern pattern, int resolutionU, int resolutionV) {
  DRAPE_ASSERT(resolutionU >= 1 && resolutionV >= 1 && std::int64_t{resolutionU} * resolutionV <= kMaxClothParticles,
               "pinnedParticles needs a resolution of at least 1 x 1 and at most kMaxClothParticles particles");
  DRAPE_ASSERT(static_cast<int>(pattern) <= static_cast<int>(PinPattern::FirstRowEnds), "no such pin pattern");
  const int lastU = resolutionU - 1;
  const int lastV = resolutionV - 1;
  switch (pattern) {
    case PinPattern::None:
      return {};
    case PinPattern::Corners:
      return {{0, 0}, {lastU, 0}, {0, lastV}, {lastU, lastV}};
    case PinPattern::FirstRowEnds:
      return {{0, 0}, {lastU, 0}};
    case PinPattern::FirstRow: {
      std::vector<GridIndex> row;
      for (int i = 0; i < resolutionU; ++i) row.push_back({i, 0});
      return row;
    }
  }
  return {};
}

const char* checkClothDef(const ClothDef& def) {
  if (!isFinite(def.origin)) return "origin must be finite";
  if (!isDirection(def.axisU)) return "axisU must be a non-zero vector";
  if (!isDirection(def.axisV)) return "axisV must be a non-zero vector";
  if (lengthSquared(cross(normalize(def.axisU), normalize(def.axisV))) < 1e-6f)
    return "axisU and axisV must not be parallel";
  if (!isPositiveFinite(def.sizeU) || !isPositiveFinite(def.sizeV)) return "size must be positive";
  if (def.sizeU > kMaxClothSize || def.sizeV > kMaxClothSize) return "size must be at most kMaxClothSize";
  if (def.resolutionU < 2 || def.resolutionV < 2) return "resolution must be at least 2 x 2";
  if (std::int64_t{def.resolutionU} * def.resolutionV > kMaxClothParticles) return "too many particles";
  if (!isMass(def.mass)) return "mass must be from kMinMass to kMaxMass";
  if (!(std::isfinite(def.thickness) && def.thickness >= 0.0f)) return "thickness must be >= 0";
  if (!(std::isfinite(def.friction) && def.friction >= 0.0f)) return "friction must be >= 0";
  if (!(def.staticFriction <= kMaxFriction) || std::isnan(def.staticFriction))
    return "staticFriction must be at most kMaxFriction (negative: the same as friction)";
  for (const GridIndex& pin : def.pinned) {
    if (pin.i < 0 || pin.i >= def.resolutionU || pin.j < 0 || pin.j >= def.resolutionV)
      return "pinned particle out of range";
  }
  for (const ConstraintParams* params : {&def.structural, &def.shear, &def.bend}) {
    const char* error = checkConstraintParams(*params);
    if (*error != '\0') return error;
  }
  return "";
}

const char* checkMeshClothDef(const MeshClothDef& def) {
  if (def.positions.empty()) return "positions: the mesh has no vertex";
  // Seams repeat vertices: a mesh may have a few times more vertices than particles.
  if (def.positions.size() > 4 * static_cast<std::size_t>(kMaxClothParticles)) return "positions: too many vertices";
  if (def.triangles.empty() || def.triangles.size() % 3 != 0)
    return "triangles: must be three vertex indices per triangle, at least one triangle";
  if (def.triangles.size() / 3 > 8 * static_cast<std::size_t>(kMaxClothParticles)) return "triangles: too many";
  Aabb box{def.positions[0], def.positions[0]};
  for (const Vec3& p : def.positions) {
    if (!isFinite(p)) return "positions: every position must be finite";
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
  }
  const Vec3 extent = box.max - box.min;
  if (!(std::max({extent.x, extent.y, extent.z}) <= kMaxClothSize))
    return "positions: the mesh must be at most kMaxClothSize across";
  for (std::uint32_t v : def.triangles)
    if (v >= def.positions.size()) return "triangles: a vertex index is out of range";
  for (std::uint32_t v : def.pinned)
    if (v >= def.positions.size()) return "pinned: a vertex index is out of range";
  if (def.bendModel != BendModel::Links && def.bendModel != BendModel::Dihedral)
    return "bendModel: must be BendModel::Links or BendModel::Dihedral";
  if (def.vertexMasses.empty()) {
    if (!isMass(def.mass)) return "mass must be from kMinMass to kMaxMass";
  } else {
    if (def.vertexMasses.size() != def.positions.size()) return "vertexMasses: must have one mass per vertex";
    double total = 0.0;
    for (float m : def.vertexMasses) {
      if (!isWithin(m, kMinVertexMass, kMaxMass)) return "vertexMasses: each must be from kMinVertexMass to kMaxMass";
      total += m;
    }
    if (!(total <= kMaxMass)) return "vertexMasses: must add up to at most kMaxMass";
  }
  if (!isWithin(def.weldDistance, 0.0f, kMaxClothSize)) return "weldDistance must be from 0 to kMaxClothSize";
  if (!(std::isfinite(def.thickness) && def.thickness >= 0.0f)) return "thickness must be >= 0";
  if (!(std::isfinite(def.friction) && def.friction >= 0.0f)) return "friction must be >= 0";
  if (!(def.staticFriction <= kMaxFriction) || std::isnan(def.staticFriction))
    return "staticFriction must be at most kMaxFriction (negative: the same as friction)";
  for (const ConstraintParams* params : {&def.structural, &def.shear, &def.bend}) {
    const char* error = checkConstraintParams(*params);
    if (*error != '\0') return error;
  }
  CleanedMesh mesh;
  return cleanMesh(def, mesh);
}

const char* checkSphereDef(const SphereDef& def) {
  if (!isFinite(def.position)) return "position must be finite";
  if (!isFinite(def.velocity) || !(length(def.velocity) <= kMaxSpeed)) return "speed must be at most kMaxSpeed";
  if (!(isPositiveFinite(def.radius) && def.radius <= kMaxRadius)) return "radius must be in (0, kMaxRadius]";
  if (!isMass(def.mass)) return "mass must be from kMinMass to kMaxMass";
  if (!isWithin(def.restitution, 0.0f, 1.0f)) return "restitution must be from 0 to 1";
  return "";
}

const char* checkCannonDef(const CannonDef& def) {
  if (!isFinite(def.position)) return "position must be finite";
  if (!isDirection(def.direction)) return "direction must be non-zero";
  if (!isWithin(def.launch.speed, 0.0f, kMaxSpeed)) return "speed must be from 0 to kMaxSpeed";
  if (!(isPositiveFinite(def.launch.radius) && def.launch.radius <= kMaxRadius))
    return "radius must be in (0, kMaxRadius]";
  if (!isMass(def.launch.mass)) return "mass must be from kMinMass to kMaxMass";
  if (!isWithin(def.launch.restitution, 0.0f, 1.0f)) return "restitution must be from 0 to 1";
  float previous = 0.0f;
  for (float t : def.fireTimes) {
    if (!(std::isfinite(t) && t >= previous)) return "fire times must be finite, >= 0 and ascending";
    previous = t;
  }
  return "";
}

const char* checkWorldDef(const WorldDef& def) {
  if (!isWithin(def.timestep, kMinTimestep, kMaxTimestep)) return "timestep must be from kMinTimestep to kMaxTimestep";
  if (def.solver.substeps < 1 || def.solver.substeps > kMaxSolverCount)
    return "substeps must be from 1 to kMaxSolverCount";
  if (def.timestep < kMinSubstep * static_cast<float>(def.solver.substeps))
    return "timestep / substeps must be at least kMinSubstep";
  if (def.solver.iterations < 1 || def.solver.iterations > kMaxSolverCount)
    return "iterations must be from 1 to kMaxSolverCount";
  if (!(std::isfinite(def.solver.tolerance) && def.solver.tolerance >= 0.0f)) return "tolerance must be >= 0";
  if (!isFinite(def.gravity) || !(length(def.gravity) <= kMaxAcceleration))
    return "gravity must be at most kMaxAcceleration";
  if (!isFinite(def.wind) || !(length(def.wind) <= kMaxWindPressure)) return "wind must be at most kMaxWindPressure";
  if (def.air && *checkAirDef(*def.air) != '\0') return checkAirDef(*def.air);
  if (!isWithin(def.damping, 0.0f, kMaxDamping)) return "damping must be from 0 to kMaxDamping";
  if (def.ground &&
      !(std::isfinite(def.ground->height) && std::isfinite(def.ground->friction) && def.ground->friction >= 0.0f))
    return "ground height must be finite and friction >= 0";
  if (def.ground && !isWithin(def.ground->restitution, 0.0f, 1.0f)) return "ground restitution must be from 0 to 1";
  if (!isFinite(def.bounds.min) || !isFinite(def.bounds.max) || def.bounds.min.x > def.bounds.max.x ||
      def.bounds.min.y > def.bounds.max.y || def.bounds.min.z > def.bounds.max.z)
    return "bounds must be a finite box with min <= max";
  if (def.maxSpheres < 0 || def.maxSpheres > kMaxSpheresLimit) return "maxSpheres must be from 0 to kMaxSpheresLimit";
  if (def.maxContacts < 0 || def.maxContacts > kMaxContactsLimit)
    return "maxContacts must be from 0 to kMaxContactsLimit";
  if (!(std::isfinite(def.restSpeed) && def.restSpeed >= 0.0f)) return "restSpeed must be >= 0";
  if (!(std::isfinite(def.cullRestSeconds) && def.cullRestSeconds >= 0.0f)) return "cullRestSeconds must be >= 0";
  if (!(def.sleep.speed > 0.0f && def.sleep.speed <= kMaxSpeed)) return "sleep speed must be > 0 and at most kMaxSpeed";
  if (!isWithin(def.sleep.seconds, 0.0f, kMaxSleepSeconds)) return "sleep seconds must be from 0 to kMaxSleepSeconds";
  if (def.threads < 0 || def.threads > kMaxThreads) return "threads must be from 0 (all) to kMaxThreads";
  return "";
}

Vec3 aimDirection(float yaw, float pitch) {
  DRAPE_ASSERT(std::isfinite(yaw) && std::isfinite(pitch), "yaw and pitch must be finite");
  const float horizontal = std::cos(pitch);
  return {-std::sin(yaw) * horizontal, std::sin(pitch), -std::cos(yaw) * horizontal};
}

}  // namespace drape
