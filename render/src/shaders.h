#pragma once
/// \file shaders.h
/// GLSL 3.30 sources of the renderer's programs.

namespace drape_render::shaders {

/// Lit surfaces: cloth (two-sided), spheres (instanced) and cannon parts. Attributes: 0 position,
/// 1 normal, 2 instance offset xyz and scale w, 3 colour.
extern const char* const kLitVertex;    ///< sun + sky ambient + specular, shadow-mapped, per vertex
extern const char* const kLitFragment;  ///< picks the front or back colour of the face
/// A cloth with a checker over its UVs: attribute 4 is the UV.
extern const char* const kCheckerVertex;             ///< the light of both faces, per vertex
extern const char* const kCheckerFragment;           ///< the checker's colour per pixel, lit
extern const char* const kDepthVertex;               ///< the lit vertex transform into the light's clip space
extern const char* const kDepthFragment;             ///< writes depth only
extern const char* const kGroundVertex;              ///< a large quad at the ground's height
extern const char* const kGroundFragment;            ///< checker squares, shadow, fog to the horizon
extern const char* const kGroundUnshadowedFragment;  ///< the same without the shadow lookup
extern const char* const kSkyVertex;                 ///< a full-screen triangle at the far plane
extern const char* const kSkyFragment;               ///< horizon-to-zenith gradient with a sun glow

}  // namespace drape_render::shaders
