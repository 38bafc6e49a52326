#pragma once
/// \file cloth_drawing.h
/// The vertices and triangles a cloth is drawn with, made once from its view and its surface: a plain
/// cloth is drawn from its particles; a checkered one from a vertex per particle and UV, so that a UV
/// seam (one particle, two UVs) splits the drawn vertices while the particle stays one.

#include <cstdint>
#include <vector>

#include "drape/world.h"
#include "drape_render/renderer.h"

namespace drape_render {

/// What a cloth's GL buffers hold apart from the positions and normals streamed every frame.
struct ClothDrawing {
  /// The particle each drawn vertex shows; empty when drawn vertex k is particle k.
  std::vector<std::uint32_t> vertexParticle;
  std::vector<float> uvs;                ///< u, v per drawn vertex; empty for a plain cloth
  std::vector<std::uint32_t> triangles;  ///< three drawn vertices per triangle, the world's winding
  int checkerSquares = 0;                ///< as ClothSurface; 0 when uvs is empty
};

/// The drawing of a cloth with a surface (or none: plain), in the world's triangles and winding. A
/// mesh cloth's surface must hold every triangle the world kept, as definition vertices that
/// ClothView::vertexParticle maps to that triangle's particles (the library drops degenerate and
/// repeated triangles and orders the rest its own way); a surface that does not fit draws it plain.
ClothDrawing clothDrawing(const drape::ClothView& cloth, const ClothSurface* surface);

}  // namespace drape_render
