#pragma once
/// \file renderer.h
/// The OpenGL 3.3 core renderer of a drape::World: sky gradient, a checkered ground, cloth (per-vertex
/// normals recomputed every frame, two-sided lighting), spheres (instanced), cannons (base and barrel
/// turned to their aim), a soft shadow map from the sun, MSAA from the target it draws into.
///
/// It reads the world only through its const views. It needs a current OpenGL 3.3 core context (from
/// GLFW or an OffscreenTarget) for its whole life, and loads GL through libepoxy. Buffers are sized when
/// a world is first drawn or changes shape; drawing a frame allocates nothing and streams the vertices
/// into those buffers.

#include <memory>
#include <string>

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

/// Counts of what the last frame drew.
struct FrameStats {
  int triangles = 0;  ///< cloth triangles
  int spheres = 0;    ///< sphere instances
  int cannons = 0;    ///< cannon models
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

  /// "llvmpipe (LLVM 15.0.6, 256 bits)": GL_RENDERER of the current context.
  static std::string rendererName();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace drape_render
