#pragma once
/// \file cloth_def.h
/// Definition of a rectangular cloth: a grid of particles linked by distance constraints
/// (Jakobsen, "Advanced Character Physics", GDC 2001). A definition is plain data; World::addCloth
/// builds the topology (constraints, triangles) and the particle state from it.

#include <cstdint>
#include <vector>

#include "drape/math.h"

namespace drape {

/// Largest number of particles one cloth may have (4,194,304 = 2048 x 2048). Scene files are checked
/// against it; the library asserts it.
inline constexpr std::int64_t kMaxClothParticles = std::int64_t{1} << 22;

/// The three families of distance constraints of a grid cloth.
enum class ConstraintKind : std::uint8_t {
  Structural = 0,  ///< (i,j)-(i+1,j) and (i,j)-(i,j+1): resists stretching
  Shear = 1,       ///< both diagonals of every cell: resists shearing
  Bend = 2,        ///< (i,j)-(i+2,j) and (i,j)-(i,j+2): resists folding
};

/// Number of ConstraintKind values.
inline constexpr int kConstraintKindCount = 3;

/// How one family of constraints behaves.
struct ConstraintParams {
  bool enabled = true;     ///< false: the family is not built at all
  float stiffness = 1.0f;  ///< fraction of the violation removed per projection, in (0, 1]
  /// XPBD compliance (inverse stiffness) in metres per newton. 0 gives Jakobsen's rigid stick; a
  /// positive value makes the stiffness independent of the iteration count and the time step
  /// (Macklin, Mueller, Chentanez, "XPBD", 2016). At most kMaxCompliance (limits.h).
  float compliance = 0.0f;
  /// Tearing by stretch: a link of this family breaks once its relative stretch (l - r) / r after a
  /// step's relaxation exceeds this (0.5: half again its rest length). 0 = never (the default: a
  /// cloth with no threshold never pays for tearing). At most kMaxTearStrain (limits.h).
  float tearStrain = 0.0f;
  /// Tearing by force: a link of a compliant family (compliance > 0) breaks once its tension after a
  /// step's relaxation, its XPBD multiplier over the substep squared (newtons), exceeds this.
  /// 0 = never. A threshold is set when the cloth is made: a cloth made with none cannot tear.
  float tearForce = 0.0f;
  /// Whether a threshold is set (the cloth may tear).
  bool tears() const { return tearStrain > 0.0f || tearForce > 0.0f; }
};

/// A particle of the grid: i runs along axis_u (0 .. resolutionU-1), j along axis_v.
struct GridIndex {
  int i = 0;  ///< index along axis_u
  int j = 0;  ///< index along axis_v
  friend constexpr bool operator==(GridIndex, GridIndex) = default;
};

/// Named pinning patterns, as in scene files.
enum class PinPattern : std::uint8_t {
  None,          ///< nothing pinned
  Corners,       ///< the four corners
  FirstRow,      ///< every particle with j = 0
  FirstRowEnds,  ///< (0,0) and (resolutionU-1, 0)
};

/// Definition of a rectangular cloth.
/// Particle (i,j) starts at origin + axisU*sizeU*i/(resolutionU-1) + axisV*sizeV*j/(resolutionV-1),
/// and is stored at index j*resolutionU + i.
struct ClothDef {
  Vec3 origin;                    ///< position of particle (0,0), metres
  Vec3 axisU{1.0f, 0.0f, 0.0f};   ///< direction of increasing i; normalised on use
  Vec3 axisV{0.0f, -1.0f, 0.0f};  ///< direction of increasing j; normalised on use
  float sizeU = 1.0f;             ///< extent along axisU, metres (> 0)
  float sizeV = 1.0f;             ///< extent along axisV, metres (> 0)
  int resolutionU = 30;           ///< particles along axisU (>= 2)
  int resolutionV = 30;           ///< particles along axisV (>= 2)
  float mass = 1.0f;        ///< total mass, kilograms (kMinMass to kMaxMass, limits.h), shared equally by the particles
  float thickness = 0.01f;  ///< collision thickness against spheres and the ground, metres (>= 0)
  /// Coulomb friction coefficient (>= 0) between the cloth and the spheres on it, held by pins or
  /// free: a ball sliding on the cloth is slowed by it (kinetic friction). With selfCollision, also
  /// between the cloth and other such cloth, its own folds included (the pair's geometric mean).
  float friction = 0.5f;
  /// Coulomb coefficient of static friction (at most kMaxFriction) between the cloth and the
  /// spheres on it: a ball resting on it does not start sliding while tan(slope) < staticFriction.
  /// With selfCollision, also between cloths, as friction. Negative: the same as friction.
  float staticFriction = -1.0f;
  std::vector<GridIndex> pinned;            ///< particles with infinite mass (they never move)
  ConstraintParams structural;              ///< stretch constraints
  ConstraintParams shear;                   ///< diagonal constraints
  ConstraintParams bend{true, 1.0f, 0.0f};  ///< skip-one constraints
  /// Long-range attachments (Kim, Chentanez, Mueller, "Long Range Attachments", 2012): each free
  /// particle may be no farther from its nearest pinned particle than it was at rest. They stop a
  /// pinned cloth from stretching however few the iterations, and cost one check per particle.
  /// Ignored when nothing is pinned.
  bool tethers = true;
  /// Self-collision and cloth-cloth collision: the cloth's particles stay `thickness` away from its
  /// own triangles and from those of every other cloth that has it on, on the side they came from
  /// (docs/physics.md, "Self-collision"). Off by default: it costs a spatial hash per step.
  bool selfCollision = false;
};

/// The particles a pattern pins on a resolutionU x resolutionV grid (at least 1 x 1, at most
/// kMaxClothParticles; asserted).
std::vector<GridIndex> pinnedParticles(PinPattern pattern, int resolutionU, int resolutionV);

/// Empty string when def can be built, otherwise what is wrong with it (in words, naming the field).
/// World::addCloth asserts this.
const char* checkClothDef(const ClothDef& def);

/// Empty string when params are usable (stiffness in (0, 1], compliance from 0 to kMaxCompliance,
/// tearStrain from 0 to kMaxTearStrain, tearForce finite and >= 0 and only with compliance > 0),
/// otherwise what is wrong with them, naming the field.
const char* checkConstraintParams(const ConstraintParams& params);

}  // namespace drape
