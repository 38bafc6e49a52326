/// \file shaders.cpp
/// GLSL sources. Shared pieces (lighting constants, shadow lookup) are concatenated by the preprocessor
/// into each stage that uses them, so every program is one self-contained string.

#include "shaders.h"

namespace drape_render::shaders {
namespace {

#define DRAPE_GLSL_VERSION "#version 330 core\n"

// Sun, sky and shadow lookup used by the lit and ground fragment stages. The shadow map is a depth
// texture compared in hardware (sampler2DShadow with linear filtering gives 2x2 PCF per tap); four
// taps on a rotated grid soften the edge further.
#define DRAPE_GLSL_LIGHTING                                                                   \
  "uniform vec3 uSunDirection;\n" /* towards the sun, unit */                                 \
  "uniform vec3 uEye;\n"                                                                      \
  "uniform sampler2DShadow uShadowMap;\n"                                                     \
  "uniform int uShadows;\n"                                                                   \
  "uniform float uShadowTexel;\n"                                                             \
  "const vec3 kSunColour = vec3(1.0, 0.96, 0.88);\n"                                          \
  "const vec3 kSkyColour = vec3(0.55, 0.68, 0.85);\n"                                         \
  "const vec3 kGroundBounce = vec3(0.32, 0.30, 0.27);\n"                                      \
  "float sunlight(vec4 lightClip, float slope, int taps) {\n"                                 \
  "  if (uShadows == 0) return 1.0;\n"                                                        \
  "  vec3 p = lightClip.xyz / lightClip.w * 0.5 + 0.5;\n"                                     \
  "  if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;\n"        \
  "  float bias = 0.0015 + 0.003 * slope;\n"                                                  \
  "  if (taps == 1) return texture(uShadowMap, vec3(p.xy, p.z - bias));\n"                    \
  "  float lit = 0.0;\n"                                                                      \
  "  lit += texture(uShadowMap, vec3(p.xy + vec2(-0.6, -1.4) * uShadowTexel, p.z - bias));\n" \
  "  lit += texture(uShadowMap, vec3(p.xy + vec2(1.4, -0.6) * uShadowTexel, p.z - bias));\n"  \
  "  lit += texture(uShadowMap, vec3(p.xy + vec2(0.6, 1.4) * uShadowTexel, p.z - bias));\n"   \
  "  lit += texture(uShadowMap, vec3(p.xy + vec2(-1.4, 0.6) * uShadowTexel, p.z - bias));\n"  \
  "  return 0.25 * lit;\n"                                                                    \
  "}\n"                                                                                       \
  "vec3 ambient(vec3 n) { return mix(kGroundBounce, kSkyColour, 0.5 + 0.5 * n.y) * 0.5; }\n"

// World position of a lit vertex: instance offset and scale (spheres), then the model matrix.
#define DRAPE_GLSL_LIT_INPUTS                 \
  "layout(location = 0) in vec3 aPosition;\n" \
  "layout(location = 1) in vec3 aNormal;\n"   \
  "layout(location = 2) in vec4 aInstance;\n" \
  "layout(location = 3) in vec3 aColour;\n"   \
  "uniform mat4 uModel;\n"                    \
  "vec4 worldPosition() { return uModel * vec4(aPosition * aInstance.w + aInstance.xyz, 1.0); }\n"

// Light on a lit vertex of normal n: the light it receives (sky ambient and the sun, shadowed) and
// its specular highlight. Colours are given in display space and light adds up in linear space
// (gamma 2): a colour c shows as sqrt(c * c * diffuse + specular).
#define DRAPE_GLSL_LIGHT_TERMS                                                                   \
  "uniform float uShininess;\n"                                                                  \
  "void lightTerms(vec3 n, vec3 world, vec4 lightClip, out vec3 diffuse, out vec3 specular) {\n" \
  "  float facing = dot(n, uSunDirection);\n"                                                    \
  "  float lit = facing > 0.0 ? sunlight(lightClip, 1.0 - facing, 4) : 0.0;\n"                   \
  "  vec3 h = normalize(uSunDirection + normalize(uEye - world));\n"                             \
  "  specular = kSunColour * (pow(max(dot(n, h), 0.0), uShininess) * 0.35 * lit);\n"             \
  "  diffuse = ambient(n) + kSunColour * max(facing, 0.0) * lit;\n"                              \
  "}\n"

}  // namespace

// Lit surfaces are shaded per vertex (Gouraud), both faces at once, and the fragment stage only picks
// the face: in a software rasteriser most of a small triangle's cost is its fragment shader, run on
// whole 4x4 blocks of pixels, and the cloth is thousands of small triangles. The cloth's vertices are
// about 7 cm apart, which keeps the shading smooth and gives ball shadows on it a soft edge.
const char* const kLitVertex = DRAPE_GLSL_VERSION DRAPE_GLSL_LIT_INPUTS DRAPE_GLSL_LIGHTING DRAPE_GLSL_LIGHT_TERMS
    "uniform mat4 uViewProjection;\n"
    "uniform mat4 uLightViewProjection;\n"
    "uniform int uTwoSided;\n"  // cloth: the back face has its own colour and the flipped normal
    "uniform vec3 uBackColour;\n"
    "out vec3 vFront;\n"
    "out vec3 vBack;\n"
    "vec3 shade(vec3 colour, vec3 n, vec3 world, vec4 lightClip) {\n"
    "  vec3 diffuse, specular;\n"
    "  lightTerms(n, world, lightClip, diffuse, specular);\n"
    "  return sqrt(colour * colour * diffuse + specular);\n"
    "}\n"
    "void main() {\n"
    "  vec4 world = worldPosition();\n"
    "  vec3 n = normalize(mat3(uModel) * aNormal);\n"
    "  vec4 lightClip = uLightViewProjection * world;\n"
    "  vFront = shade(aColour, n, world.xyz, lightClip);\n"
    "  vBack = uTwoSided == 1 ? shade(uBackColour, -n, world.xyz, lightClip) : vFront;\n"
    "  gl_Position = uViewProjection * world;\n"
    "}\n";

const char* const kLitFragment = DRAPE_GLSL_VERSION
    "in vec3 vFront;\n"
    "in vec3 vBack;\n"
    "out vec4 fragColour;\n"
    "void main() { fragColour = vec4(gl_FrontFacing ? vFront : vBack, 1.0); }\n";

// A checkered cloth: the light of both faces per vertex as for kLitVertex, and the colour per pixel,
// since the checker's squares are smaller than the cloth's triangles may be.
const char* const kCheckerVertex = DRAPE_GLSL_VERSION DRAPE_GLSL_LIT_INPUTS DRAPE_GLSL_LIGHTING DRAPE_GLSL_LIGHT_TERMS
    "layout(location = 4) in vec2 aUv;\n"
    "uniform mat4 uViewProjection;\n"
    "uniform mat4 uLightViewProjection;\n"
    "out vec3 vFrontDiffuse;\n"
    "out vec3 vFrontSpecular;\n"
    "out vec3 vBackDiffuse;\n"
    "out vec3 vBackSpecular;\n"
    "out vec2 vUv;\n"
    "void main() {\n"
    "  vec4 world = worldPosition();\n"
    "  vec3 n = normalize(mat3(uModel) * aNormal);\n"
    "  vec4 lightClip = uLightViewProjection * world;\n"
    "  lightTerms(n, world.xyz, lightClip, vFrontDiffuse, vFrontSpecular);\n"
    "  lightTerms(-n, world.xyz, lightClip, vBackDiffuse, vBackSpecular);\n"
    "  vUv = aUv;\n"
    "  gl_Position = uViewProjection * world;\n"
    "}\n";

// Squares of uSquares per UV unit, alternately the face's colour and that colour paled towards cream,
// their edges smoothed over a pixel (fwidth) and faded to the mean where they get smaller than one.
// t = uv * squares / 2 + 1/4 puts the square edges on whole multiples of 1 / squares: square (0, 0),
// from UV (0, 0), has the face's own colour.
const char* const kCheckerFragment = DRAPE_GLSL_VERSION
    "uniform vec3 uFrontColour;\n"
    "uniform vec3 uBackColour;\n"
    "uniform float uSquares;\n"
    "in vec3 vFrontDiffuse;\n"
    "in vec3 vFrontSpecular;\n"
    "in vec3 vBackDiffuse;\n"
    "in vec3 vBackSpecular;\n"
    "in vec2 vUv;\n"
    "out vec4 fragColour;\n"
    "const vec3 kPale = vec3(0.96, 0.94, 0.86);\n"
    "void main() {\n"
    "  vec2 t = vUv * (0.5 * uSquares) + 0.25;\n"
    "  vec2 width = max(fwidth(t), vec2(1e-4));\n"
    "  vec2 edge = clamp((abs(fract(t) - 0.5) - 0.25) / width + 0.5, 0.0, 1.0);\n"
    "  float checker = mix(edge.x, 1.0 - edge.x, edge.y);\n"
    "  checker = mix(checker, 0.5, clamp(max(width.x, width.y) * 2.0 - 1.0, 0.0, 1.0));\n"
    "  vec3 colour = mix(gl_FrontFacing ? uFrontColour : uBackColour, kPale, 0.6 * checker);\n"
    "  colour *= colour;\n"
    "  vec3 shade = gl_FrontFacing ? colour * vFrontDiffuse + vFrontSpecular : colour * vBackDiffuse + vBackSpecular;\n"
    "  fragColour = vec4(sqrt(shade), 1.0);\n"
    "}\n";

const char* const kDepthVertex = DRAPE_GLSL_VERSION DRAPE_GLSL_LIT_INPUTS
    "uniform mat4 uLightViewProjection;\n"
    "void main() { gl_Position = uLightViewProjection * worldPosition(); }\n";

const char* const kDepthFragment = DRAPE_GLSL_VERSION "void main() {}\n";

const char* const kGroundVertex = DRAPE_GLSL_VERSION
    "layout(location = 0) in vec2 aCorner;\n"  // -1..1
    "uniform float uHeight;\n"
    "uniform vec2 uExtent;\n"  // half sizes along x and z
    "uniform vec2 uCentre;\n"
    "uniform mat4 uViewProjection;\n"
    "uniform mat4 uLightViewProjection;\n"
    "uniform vec3 uEye;\n"
    "out vec3 vWorld;\n"
    "out vec4 vLightClip;\n"
    "out float vFog;\n"  // per vertex of a fine grid: saves a square root per pixel
    "void main() {\n"
    "  vec4 world = vec4(uCentre.x + aCorner.x * uExtent.x, uHeight, uCentre.y + aCorner.y * uExtent.y, 1.0);\n"
    "  vWorld = world.xyz;\n"
    "  vFog = clamp((length(world.xyz - uEye) - 15.0) / 45.0, 0.0, 1.0);\n"
    "  vLightClip = uLightViewProjection * world;\n"
    "  gl_Position = uViewProjection * world;\n"
    "}\n";

// The ground's fragment stage, with or without the shadow lookup. llvmpipe runs both sides of every
// branch, so the renderer draws the patch of ground where shadows can fall with the first and the
// rest with the second, rather than one program that tests.
#define DRAPE_GLSL_GROUND_FRAGMENT(SUNLIGHT)                                                                         \
  DRAPE_GLSL_VERSION DRAPE_GLSL_LIGHTING                                                                             \
      "uniform vec3 uHorizonColour;\n"                                                                               \
      "in vec3 vWorld;\n"                                                                                            \
      "in vec4 vLightClip;\n"                                                                                        \
      "in float vFog;\n"                                                                                             \
      "out vec4 fragColour;\n"                                                                                       \
      "void main() {\n" /* Checker of 1 m squares, its edges smoothed over one pixel (fwidth) against aliasing. */   \
      "  vec2 cell = vWorld.xz;\n"                                                                                   \
      "  vec2 width = max(fwidth(cell), vec2(1e-4));\n"                                                              \
      "  vec2 edge = clamp((abs(fract(cell) - 0.5) - 0.25) / width + 0.5, 0.0, 1.0);\n"                              \
      "  float checker = mix(edge.x, 1.0 - edge.x, edge.y);\n"                                                       \
      "  float fade = clamp(max(width.x, width.y) * 2.0, 0.0, 1.0);\n"                                               \
      "  checker = mix(checker, 0.5, fade);\n" /* The two squares' colours, squared (linear), lit by sky and sun. */ \
      "  vec3 colour = mix(vec3(0.25, 0.27, 0.23), vec3(0.436, 0.462, 0.397), checker);\n"                           \
      "  float sun = max(uSunDirection.y, 0.0) * " SUNLIGHT                                                          \
      ";\n"                                                                                                          \
      "  vec3 shade = colour * (ambient(vec3(0.0, 1.0, 0.0)) + kSunColour * sun);\n"                                 \
      "  fragColour = vec4(mix(sqrt(shade), uHorizonColour, vFog), 1.0);\n"                                          \
      "}\n"

const char* const kGroundFragment = DRAPE_GLSL_GROUND_FRAGMENT("sunlight(vLightClip, 1.0 - uSunDirection.y, 1)");
const char* const kGroundUnshadowedFragment = DRAPE_GLSL_GROUND_FRAGMENT("1.0");

const char* const kSkyVertex = DRAPE_GLSL_VERSION
    // A screen-covering grid at the far plane; the gradient is computed per vertex and interpolated,
    // which costs almost nothing per pixel (the sky covers half the image). uRight and uUp are scaled by
    // the half extents of the image plane at distance 1.
    "layout(location = 0) in vec2 aCorner;\n"  // -1..1
    "uniform vec3 uRight;\n"
    "uniform vec3 uUp;\n"
    "uniform vec3 uForward;\n"
    "uniform vec3 uHorizonColour;\n"
    "out vec3 vColour;\n"
    "void main() {\n"
    "  vec3 d = normalize(uForward + aCorner.x * uRight + aCorner.y * uUp);\n"
    "  vec3 zenith = vec3(0.20, 0.38, 0.68);\n"
    "  vec3 below = vec3(0.42, 0.43, 0.42);\n"
    "  vColour = d.y >= 0.0 ? mix(uHorizonColour, zenith, sqrt(d.y)) : mix(uHorizonColour, below, min(-d.y * 6.0, "
    "1.0));\n"
    "  gl_Position = vec4(aCorner, 1.0, 1.0);\n"
    "}\n";

const char* const kSkyFragment = DRAPE_GLSL_VERSION
    "in vec3 vColour;\n"
    "out vec4 fragColour;\n"
    "void main() { fragColour = vec4(vColour, 1.0); }\n";

}  // namespace drape_render::shaders
