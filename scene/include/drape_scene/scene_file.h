#pragma once
/// \file scene_file.h
/// Scene files: JSON descriptions of a world (settings, cloths, spheres, cannons, colliders, a camera),
/// read into the library's definition structs. Every field is checked; a failure is one message of the form
/// "<file>: <field path>: <what is expected>", for example
/// "scenes/x.json: cloths[0].resolution: expected two integers >= 2, got [1, 30]".
/// The format is documented in docs/scene-format.md.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drape/cloth_def.h"
#include "drape/collider_def.h"
#include "drape/limits.h"
#include "drape/math.h"
#include "drape/mesh_cloth_def.h"
#include "drape/projectile.h"
#include "drape/world_def.h"

namespace drape_scene {

/// A cloth made from a mesh file ("mesh" in the scene), ready for the library.
struct ClothMesh {
  std::string file;              ///< the mesh file, as resolved against the scene file's folder
  drape::MeshClothDef def;       ///< transformed, pinned and with the scene's parameters
  std::vector<float> cornerUvs;  ///< two per triangle corner of def.triangles, or empty (mesh_file.h)
};

/// A cloth of the scene with the name it has in the file: a grid, or a mesh when mesh is set.
struct NamedCloth {
  std::string name;                       ///< unique in the scene, non-empty, without '#'
  drape::ClothDef cloth;                  ///< what the library builds, for a grid cloth
  std::shared_ptr<const ClothMesh> mesh;  ///< a mesh cloth (shared: scenes are copied); null for a grid
  /// Squares of a checker drawn over the cloth's UVs, along each side of the UV square [0, 1]^2
  /// ("pattern": "checker"); 0 for a plain cloth. Only a renderer reads it. A grid's UVs are
  /// (i / (nu - 1), j / (nv - 1)); a mesh cloth with a checker has UVs (ClothMesh::cornerUvs).
  int checkerSquares = 0;
  /// The collider its pinned particles are attached to ("attach_to"), as an index into
  /// Scene::colliders: they follow it as it moves, and the tethers follow them. -1: pins stay put.
  int attachedTo = -1;

  /// The parameters of one family, of whichever form the cloth has.
  const drape::ConstraintParams& params(drape::ConstraintKind kind) const;
};

/// A placed sphere of the scene with the name it has in the file.
struct NamedSphere {
  std::string name;         ///< unique in the scene, non-empty, without '#'
  drape::SphereDef sphere;  ///< what the library places
};

/// A cannon of the scene with the name it has in the file. Its shots are named "<name>#<k>".
struct NamedCannon {
  std::string name;         ///< unique in the scene, non-empty, without '#'
  drape::CannonDef cannon;  ///< what the library adds
};

/// Scripted motion of a kinematic collider, which the library does not know: whoever steps the
/// scene moves the collider to its place before each step (stepScene in scene_motion.h).
struct ColliderOscillation {
  /// metres: the collider's origin is at position + amplitude * sin(2 pi t / period) at time t
  drape::Vec3 amplitude;
  float period = 1.0f;  ///< seconds of one swing there and back (> 0)
};

/// A collider of the scene with the name it has in the file (colliders have no required name).
struct NamedCollider {
  std::string name;                                ///< unique in the scene when given; empty when not
  drape::ColliderDef collider;                     ///< what the library adds, placed where it is at t = 0
  std::optional<ColliderOscillation> oscillation;  ///< absent: it moves by its velocities alone
  std::string meshFile;  ///< a mesh collider's file, as resolved against the scene file's folder
};

/// Where a renderer looks from. The simulation ignores it.
struct SceneCamera {
  drape::Vec3 position;  ///< eye position, metres
  drape::Vec3 target;    ///< point looked at, metres (different from position)
  float fov = 45.0f;     ///< vertical field of view, degrees, in (0, 180)
};

/// Everything a scene file describes, validated.
struct Scene {
  std::string path;                      ///< the file it was read from (as given), used in messages
  std::string description;               ///< free text; empty when the file has none
  drape::WorldDef world;                 ///< settings of the world
  std::vector<NamedCloth> cloths;        ///< in file order
  std::vector<NamedSphere> spheres;      ///< in file order
  std::vector<NamedCannon> cannons;      ///< in file order
  std::vector<NamedCollider> colliders;  ///< in file order: the world's ColliderId{i} (not the ground)
  std::optional<SceneCamera> camera;     ///< absent when the file has no "camera"
};

/// A scene, or why there is none.
struct SceneResult {
  std::optional<Scene> scene;  ///< set on success
  /// On failure: "<file>: <field path>: <what is expected>" (or "<file>: <what went wrong>" when the
  /// file cannot be read or is not JSON). Empty on success.
  std::string error;

  /// True when scene holds a valid scene.
  bool ok() const { return scene.has_value(); }
};

/// Reads and validates a scene file. Never throws. A mesh file (.obj, .gltf, .glb) is a scene of
/// its own: the mesh as a 1 kg cloth with its highest 2 % of vertices pinned, moved to stand centred
/// a quarter of its size above a ground, a camera and a cannon in front of it.
SceneResult loadSceneFile(const std::string& path);

/// Validates scene text; pathForMessages names it in error messages and becomes Scene::path.
/// Never throws.
SceneResult parseScene(std::string_view jsonText, const std::string& pathForMessages);

/// Largest accepted substeps and iterations: a typo such as 10000 would make a step take seconds.
using drape::kMaxSolverCount;

}  // namespace drape_scene
