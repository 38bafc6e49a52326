#pragma once
/// \file renderer.h
/// The OpenGL 3.3 core renderer of a drape::World: sky gradient, a checkered ground, cloth (per-vertex
/// normals recomputed every frame, two-sided lighting), spheres (instanced), cannons (base and barrel
/// turned to their aim), colliders, a soft shadow map from the sun, MSAA from the target it draws into.
///
/// It reads the world only through its const views. The world has no UVs: a caller that has them (the
/// demo and `drape render`, from the scene) gives them with setClothSurfaces, and a cloth with a
/// checker is drawn with its vertices split where its UVs have seams, lit by normals averaged over each
/// particle (no seam in the lighting). Nor does it show its colliders' shapes, only where they are: the
/// caller gives the shapes with setColliderShapes. It needs a current OpenGL 3.3 core context (from
/// GLFW or an OffscreenTarget) for its whole life, and loads GL through libepoxy. Buffers are sized when
/// a world is first drawn or changes shape; drawing a frame allocates nothing and streams the vertices
/// into those buffers.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "drape/collider_def.h"
#include "drape/ids.h"
#include "drape_render/camera.h"

namespace drape {
class World;
}

namespace drape_render {

/// What to draw and how.
struct RenderOptions {
  bool wireframe = false;  ///< cloth drawn as lines instead of shaded triangles
  bool shadows = true;     ///< shadow map pass (off: no shadows, faster)
  /// A cloth particle to mark (the one being dragged); none when cloth is invalid.
  drape::ClothId highlightCloth;
  int highlightParticle = -1;  ///< index in highlightCloth
};

/// How one cloth's surface is painted: its colour alone, or a checker of its colour and a paler tone
/// over its UVs.
struct ClothSurface {
  /// Squares of the checker along each side of the UV square [0, 1]^2; 0: plain colour.
  int checkerSquares = 0;
  /// A mesh cloth's triangles as its definition has them (MeshClothDef::triangles: vertex indices of
  /// the definition, which ClothView::vertexParticle maps to particles), with two UVs per corner of
  /// them in cornerUvs. Both empty for a grid cloth, whose UVs are (i / (nu - 1), j / (nv - 1)).
  std::vector<std::uint32_t> triangles;
  std::vector<float> cornerUvs;  ///< u, v per corner of triangles (six per triangle)
};

/// Counts of what the last frame drew.
struct FrameStats {
  int triangles = 0;  ///< cloth triangles
  int spheres = 0;    ///< sphere instances
  int cannons = 0;    ///< cannon models
  int colliders = 0;  ///< collider models
};

/// Draws worlds. Not copyable; owns GL objects of the context current when it was made.
class Renderer {
 public:
  /// Compiles the shaders and builds the static meshes. On failure (a shader does not compile, GL is
  /// older than 3.3) error() says why and draw() does nothing.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Empty when the renderer is usable; otherwise what went wrong.
  const std::string& error() const;

  /// Draws the world from the camera into the framebuffer bound now, a viewport of width x height
  /// pixels (clears it first). Allocates only when the world's cloths changed since the last frame.
  FrameStats draw(const drape::World& world, const Camera& camera, int width, int height,
                  const RenderOptions& options = {});

  /// The surfaces of the world's cloths from the next frame on, by cloth index (World::clothId(i)),
  /// kept for later worlds until the next call. A cloth beyond the list is plain, and so is a mesh
  /// cloth whose triangles are not the surface's (another mesh) or whose surface has no UVs.
  void setClothSurfaces(std::vector<ClothSurface> surfaces);

  /// The shapes of the world's colliders, by collider index (ColliderId{i}), for this and later
  /// worlds until the next call: each is drawn where World::collider puts it, a neutral wood colour,
  /// shadowed and casting shadows (a plane as a square 120 m across). A collider beyond the list is not
  /// drawn. Builds the shapes' buffers now, in the current context; frames then only place them.
  void setColliderShapes(std::span<const drape::ColliderShape> shapes);

  /// "llvmpipe (LLVM 15.0.6, 256 bits)": GL_RENDERER of the current context.
  static std::string rendererName();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace drape_render
