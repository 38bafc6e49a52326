#include <cmath>

#include "drape/cloth_def.h"
#include "drape/projectile.h"
#include "drape/world_def.h"

namespace drape {
namespace {

bool isPositiveFinite(float v) { return std::isfinite(v) && v > 0.0f; }

const char* checkConstraintParams(const ConstraintParams& params) {
  if (!(params.stiffness > 0.0f && params.stiffness <= 1.0f)) return "stiffness must be in (0, 1]";
  if (!(std::isfinite(params.compliance) && params.compliance >= 0.0f)) return "compliance must be >= 0";
  return "";
}

}  // namespace

std::vector<GridIndex> pinnedParticles(PinPattern pattern, int resolutionU, int resolutionV) {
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
  if (!isFinite(def.axisU) || lengthSquared(def.axisU) <= 0.0f) return "axisU must be a non-zero vector";
  if (!isFinite(def.axisV) || lengthSquared(def.axisV) <= 0.0f) return "axisV must be a non-zero vector";
  if (lengthSquared(cross(normalize(def.axisU), normalize(def.axisV))) < 1e-6f)
    return "axisU and axisV must not be parallel";
  if (!isPositiveFinite(def.sizeU) || !isPositiveFinite(def.sizeV)) return "size must be positive";
  if (def.resolutionU < 2 || def.resolutionV < 2) return "resolution must be at least 2 x 2";
  if (std::int64_t{def.resolutionU} * def.resolutionV > kMaxClothParticles) return "too many particles";
  if (!isPositiveFinite(def.mass)) return "mass must be positive";
  if (!(std::isfinite(def.thickness) && def.thickness >= 0.0f)) return "thickness must be >= 0";
  if (!(std::isfinite(def.friction) && def.friction >= 0.0f)) return "friction must be >= 0";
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

const char* checkSphereDef(const SphereDef& def) {
  if (!isFinite(def.position)) return "position must be finite";
  if (!isFinite(def.velocity)) return "velocity must be finite";
  if (!isPositiveFinite(def.radius)) return "radius must be positive";
  if (!isPositiveFinite(def.mass)) return "mass must be positive";
  return "";
}

const char* checkCannonDef(const CannonDef& def) {
  if (!isFinite(def.position)) return "position must be finite";
  if (!isFinite(def.direction) || lengthSquared(def.direction) <= 0.0f) return "direction must be non-zero";
  if (!(std::isfinite(def.launch.speed) && def.launch.speed >= 0.0f)) return "speed must be >= 0";
  if (!isPositiveFinite(def.launch.radius)) return "radius must be positive";
  if (!isPositiveFinite(def.launch.mass)) return "mass must be positive";
  float previous = 0.0f;
  for (float t : def.fireTimes) {
    if (!(std::isfinite(t) && t >= previous)) return "fire times must be finite, >= 0 and ascending";
    previous = t;
  }
  return "";
}

const char* checkWorldDef(const WorldDef& def) {
  if (!isPositiveFinite(def.timestep)) return "timestep must be positive";
  if (def.solver.substeps < 1) return "substeps must be >= 1";
  if (def.solver.iterations < 1) return "iterations must be >= 1";
  if (!(std::isfinite(def.solver.tolerance) && def.solver.tolerance >= 0.0f)) return "tolerance must be >= 0";
  if (!isFinite(def.gravity)) return "gravity must be finite";
  if (!isFinite(def.wind)) return "wind must be finite";
  if (!(std::isfinite(def.damping) && def.damping >= 0.0f)) return "damping must be >= 0";
  if (def.ground &&
      !(std::isfinite(def.ground->height) && std::isfinite(def.ground->friction) && def.ground->friction >= 0.0f))
    return "ground height must be finite and friction >= 0";
  if (!isFinite(def.bounds.min) || !isFinite(def.bounds.max) || def.bounds.min.x > def.bounds.max.x ||
      def.bounds.min.y > def.bounds.max.y || def.bounds.min.z > def.bounds.max.z)
    return "bounds must be a finite box with min <= max";
  if (def.maxSpheres < 0) return "maxSpheres must be >= 0";
  if (def.maxContacts < 0) return "maxContacts must be >= 0";
  if (!(std::isfinite(def.restSpeed) && def.restSpeed >= 0.0f)) return "restSpeed must be >= 0";
  if (!(std::isfinite(def.cullRestSeconds) && def.cullRestSeconds >= 0.0f)) return "cullRestSeconds must be >= 0";
  if (def.threads < 0 || def.threads > kMaxThreads) return "threads must be from 0 (all) to kMaxThreads";
  return "";
}

Vec3 aimDirection(float yaw, float pitch) {
  const float horizontal = std::cos(pitch);
  return {-std::sin(yaw) * horizontal, std::sin(pitch), -std::cos(yaw) * horizontal};
}

}  // namespace drape
