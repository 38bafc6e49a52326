/// \file renderer.cpp
/// One frame: stream the cloth vertices and sphere instances into their buffers, place the colliders,
/// draw the shadow map from the sun, then cloth, spheres, cannons, colliders, ground and sky from the
/// camera.

#include "drape_render/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

#include "cloth_drawing.h"
#include "drape/world.h"
#include "gl_program.h"
#include "meshes.h"
#include "shaders.h"

namespace drape_render {
namespace {

using drape::Vec3;

constexpr int kShadowMapSize = 1024;  // texels per side; the map is fitted to the cloths and cannons
constexpr float kNearPlane = 0.05f;
constexpr float kFarPlane = 500.0f;
constexpr float kGroundExtent = 60.0f;  // half size of the ground quad; fog hides its edge
// Cells per side of the grids that carry per-vertex fog and sky colour. Few and large: llvmpipe pays
// per triangle as well as per pixel (a 48 x 48 ground cost 2 ms more than 16 x 16).
constexpr int kGroundGrid = 16;  // 7.5 m cells; fog changes slowly over them
constexpr int kPatchGrid = 4;    // the shadowed patch, a few metres across
constexpr int kSkyGrid = 8;
constexpr float kBarrelLength = 1.0f;  // cannon model, metres
constexpr float kBarrelRadius = 0.1f;
constexpr float kYokeDepth = 0.2f;            // trunnions to the bottom of the yoke
constexpr float kTallestStand = 1.8f;         // higher cannons have no stand to the ground
constexpr float kShadowedSphereReach = 5.0f;  // metres around the cloths and cannons
constexpr float kHighlightRadius = 0.045f;
// Colliders: vertices of a box's faces about this far apart, so that shadows show on them (lighting
// is per vertex); those with a bounding radius up to the reach are fitted into the shadow map (a
// floor 100 m across would spread it thin).
constexpr float kColliderCell = 0.1f;
constexpr float kShadowedColliderReach = 5.0f;
constexpr int kPlaneCells = 32;
constexpr int kCapsuleSlices = 32, kCapsuleStacks = 16;
const Vec3 kSunDirection = drape::normalize(Vec3{0.35f, 0.85f, 0.5f});
const Vec3 kHorizonColour{0.78f, 0.82f, 0.86f};

/// Front colours of cloths, by cloth index; the back is the same hue, paler.
const Vec3 kClothColours[] = {
    {0.72f, 0.10f, 0.10f},  // crimson
    {0.06f, 0.46f, 0.50f},  // teal
    {0.40f, 0.16f, 0.55f},  // violet
    {0.18f, 0.48f, 0.14f},  // green
};
const Vec3 kBackTint{0.92f, 0.90f, 0.82f};
const Vec3 kCannonBallColour{0.95f, 0.68f, 0.08f};  // amber
const Vec3 kPlacedSphereColour{0.80f, 0.80f, 0.83f};
const Vec3 kHighlightColour{1.0f, 0.95f, 0.2f};
const Vec3 kBarrelColour{0.16f, 0.17f, 0.19f};
const Vec3 kCarriageColour{0.42f, 0.26f, 0.13f};
const Vec3 kColliderColour{0.63f, 0.58f, 0.50f};  // pale oak: a neutral tone, no cloth's hue

Vec3 backColour(Vec3 front) { return front + (kBackTint - front) * 0.35f; }

// --- small matrix helpers (column-major, as Mat4) ---

Mat4 translation(Vec3 t) {
  Mat4 m;
  m.m[12] = t.x;
  m.m[13] = t.y;
  m.m[14] = t.z;
  return m;
}

Mat4 scaling(Vec3 s) {
  Mat4 m;
  m.m[0] = s.x;
  m.m[5] = s.y;
  m.m[10] = s.z;
  return m;
}

Mat4 rotationY(float angle) {
  Mat4 m;
  m.m[0] = std::cos(angle);
  m.m[2] = -std::sin(angle);
  m.m[8] = std::sin(angle);
  m.m[10] = std::cos(angle);
  return m;
}

Mat4 rotationX(float angle) {
  Mat4 m;
  m.m[5] = std::cos(angle);
  m.m[6] = std::sin(angle);
  m.m[9] = -std::sin(angle);
  m.m[10] = std::cos(angle);
  return m;
}

Mat4 rotationZ(float angle) {
  Mat4 m;
  m.m[0] = std::cos(angle);
  m.m[1] = std::sin(angle);
  m.m[4] = -std::sin(angle);
  m.m[5] = std::cos(angle);
  return m;
}

Mat4 orthographic(float halfWidth, float nearPlane, float farPlane) {
  Mat4 m;
  m.m[0] = 1.0f / halfWidth;
  m.m[5] = 1.0f / halfWidth;
  m.m[10] = -2.0f / (farPlane - nearPlane);
  m.m[14] = -(farPlane + nearPlane) / (farPlane - nearPlane);
  return m;
}

Mat4 operator*(const Mat4& a, const Mat4& b) { return multiply(a, b); }

/// The matrix of a rigid placement: its rotated axes as columns, then its position.
Mat4 placement(const drape::Transform& pose) {
  Mat4 m;
  const Vec3 axes[3] = {drape::rotate(pose.rotation, {1.0f, 0.0f, 0.0f}),
                        drape::rotate(pose.rotation, {0.0f, 1.0f, 0.0f}),
                        drape::rotate(pose.rotation, {0.0f, 0.0f, 1.0f})};
  for (int column = 0; column < 3; ++column) {
    m.m[column * 4 + 0] = axes[column].x;
    m.m[column * 4 + 1] = axes[column].y;
    m.m[column * 4 + 2] = axes[column].z;
  }
  m.m[12] = pose.position.x;
  m.m[13] = pose.position.y;
  m.m[14] = pose.position.z;
  return m;
}

/// Growing box; empty until the first point.
struct Bounds {
  Vec3 min{1e30f, 1e30f, 1e30f}, max{-1e30f, -1e30f, -1e30f};
  void include(Vec3 p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  bool empty() const { return min.x > max.x; }
};

/// A static mesh in GL buffers: attributes 0 (position) and 1 (normal).
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei indexCount = 0;

  void create(const MeshData& mesh) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glGenBuffers(1, &ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    indexCount = GLsizei(mesh.indices.size());
    glBindVertexArray(0);
  }

  void destroy() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ebo);
    *this = {};
  }
};

/// One cloth's GL buffers and the CPU copies of its vertices streamed per frame: positions and normals
/// per particle, and per drawn vertex when a checker splits them at UV seams (cloth_drawing.h).
struct ClothMesh {
  GLuint vao = 0, vbo = 0, uvVbo = 0, ebo = 0;
  GLsizei indexCount = 0;
  int checkerSquares = 0;
  const std::uint32_t* triangles = nullptr;   // the topology the buffers were made for
  std::size_t triangleCorners = 0;            // and its size
  std::vector<float> particleVertices;        // 6 floats per particle: position, normal
  std::vector<std::uint32_t> vertexParticle;  // the particle of each drawn vertex; empty: the same index
  std::vector<float> vertices;                // 6 floats per drawn vertex, when they are split

  void create(const drape::ClothView& cloth, const ClothSurface* surface) {
    const ClothDrawing drawing = clothDrawing(cloth, surface);
    particleVertices.assign(cloth.x.size() * 6, 0.0f);
    vertexParticle = drawing.vertexParticle;
    vertices.assign(vertexParticle.size() * 6, 0.0f);
    checkerSquares = drawing.checkerSquares;
    triangles = cloth.triangles.data();
    triangleCorners = cloth.triangles.size();
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(streamed().size() * sizeof(float)), nullptr, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    if (!drawing.uvs.empty()) {
      glGenBuffers(1, &uvVbo);
      glBindBuffer(GL_ARRAY_BUFFER, uvVbo);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(drawing.uvs.size() * sizeof(float)), drawing.uvs.data(), GL_STATIC_DRAW);
      glEnableVertexAttribArray(4);
      glVertexAttribPointer(4, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    }
    glGenBuffers(1, &ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(drawing.triangles.size() * sizeof(std::uint32_t)),
                 drawing.triangles.data(), GL_STATIC_DRAW);
    indexCount = GLsizei(drawing.triangles.size());
    glBindVertexArray(0);
  }

  void destroy() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &uvVbo);
    glDeleteBuffers(1, &ebo);
    vao = vbo = uvVbo = ebo = 0;
  }

  bool fits(const drape::ClothView& cloth) const {
    return triangles == cloth.triangles.data() && triangleCorners == cloth.triangles.size() &&
           particleVertices.size() == cloth.x.size() * 6;
  }

  /// What the vertex buffer holds: the particles' vertices, or the drawn vertices split from them.
  const std::vector<float>& streamed() const { return vertexParticle.empty() ? particleVertices : vertices; }

  /// Copies positions and recomputes smooth normals (area-weighted face normals, per particle, so a
  /// UV seam has none in the lighting), then uploads.
  void stream(const drape::ClothView& cloth, Bounds& bounds) {
    const std::size_t count = cloth.x.size();
    for (std::size_t p = 0; p < count; ++p) {
      float* v = &particleVertices[p * 6];
      v[0] = cloth.x[p];
      v[1] = cloth.y[p];
      v[2] = cloth.z[p];
      v[3] = v[4] = v[5] = 0.0f;
      bounds.include({v[0], v[1], v[2]});
    }
    for (std::size_t t = 0; t + 2 < cloth.triangles.size(); t += 3) {
      float* a = &particleVertices[cloth.triangles[t] * 6];
      float* b = &particleVertices[cloth.triangles[t + 1] * 6];
      float* c = &particleVertices[cloth.triangles[t + 2] * 6];
      const Vec3 n =
          drape::cross(Vec3{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, Vec3{c[0] - a[0], c[1] - a[1], c[2] - a[2]});
      for (float* v : {a, b, c}) {
        v[3] += n.x;
        v[4] += n.y;
        v[5] += n.z;
      }
    }
    for (std::size_t p = 0; p < count; ++p) {
      float* v = &particleVertices[p * 6 + 3];
      const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (length > 1e-12f) {
        v[0] /= length;
        v[1] /= length;
        v[2] /= length;
      } else {
        v[0] = v[2] = 0.0f;
        v[1] = 1.0f;
      }
    }
    for (std::size_t k = 0; k < vertexParticle.size(); ++k)
      std::copy_n(&particleVertices[std::size_t(vertexParticle[k]) * 6], 6, &vertices[k * 6]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(streamed().size() * sizeof(float)), streamed().data());
  }
};

/// One part of a cannon model: a mesh, its model matrix and colour.
struct Part {
  const GpuMesh* mesh = nullptr;
  Mat4 model;
  Vec3 colour;
};

constexpr int kFloatsPerInstance = 7;  // offset xyz, scale, colour rgb

/// A collider's mesh in its own frame, built from its shape.
struct ColliderMeshOf {
  MeshData operator()(const drape::PlaneShape&) const { return planeMesh(kGroundExtent, kPlaneCells); }
  MeshData operator()(const drape::SphereShape& sphere) const {
    return capsuleMesh(sphere.radius, 0.0f, kCapsuleSlices, kCapsuleStacks);
  }
  MeshData operator()(const drape::CapsuleShape& capsule) const {
    return capsuleMesh(capsule.radius, capsule.halfHeight, kCapsuleSlices, kCapsuleStacks);
  }
  MeshData operator()(const drape::BoxShape& box) const { return dividedBoxMesh(box.halfExtents, kColliderCell); }
  MeshData operator()(const drape::TriangleMeshShape& mesh) const { return facetedMesh(mesh.vertices, mesh.triangles); }
};

/// One collider's model: its mesh, made once from its shape, and where this frame puts it.
struct ColliderModel {
  GpuMesh mesh;
  bool closed = true;   // a solid, whose back faces are culled; a plane or a mesh is drawn two-sided
  float reach = -1.0f;  // farthest vertex from its origin, m; -1 for a plane (it has no bound)
  bool placed = false;  // the world of this frame has it
  Mat4 model;           // its placement in this frame

  void create(const drape::ColliderShape& shape) {
    const MeshData data = std::visit(ColliderMeshOf{}, shape);
    mesh.create(data);
    closed =
        !std::holds_alternative<drape::PlaneShape>(shape) && !std::holds_alternative<drape::TriangleMeshShape>(shape);
    reach = 0.0f;
    for (std::size_t k = 0; k + 5 < data.vertices.size(); k += 6)
      reach = std::max(reach, drape::length({data.vertices[k], data.vertices[k + 1], data.vertices[k + 2]}));
    if (std::holds_alternative<drape::PlaneShape>(shape)) reach = -1.0f;
  }
};

/// Triangles of an n x n grid over [-1, 1]^2, two floats per vertex, counter-clockwise seen from +z
/// (the ground's quad maps y to z, which makes it face up; the sky's faces the camera).
std::vector<float> gridCorners(int n) {
  std::vector<float> corners;
  auto corner = [&corners, n](int i, int j) {
    corners.push_back(-1.0f + 2.0f * float(i) / float(n));
    corners.push_back(-1.0f + 2.0f * float(j) / float(n));
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      corner(i, j), corner(i + 1, j), corner(i + 1, j + 1);
      corner(i, j), corner(i + 1, j + 1), corner(i, j + 1);
    }
  }
  return corners;
}

void createGrid(int n, GLuint& vao, GLuint& vbo, GLsizei& vertexCount) {
  const std::vector<float> corners = gridCorners(n);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(float)), corners.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  vertexCount = GLsizei(corners.size() / 2);
}

}  // namespace

struct Renderer::State {
  std::string error;
  GlProgram lit, checker, depth, ground, groundUnshadowed, sky;
  GpuMesh sphere, cylinder, box;
  GLuint sphereVao = 0;  // the sphere mesh plus per-instance attributes 2 and 3
  GLuint instanceBuffer = 0;
  int instanceCapacity = 0;
  std::vector<float> instances;
  std::vector<drape::SphereId> liveSpheres;
  int instanceCount = 0;
  GLuint groundVao = 0, groundVbo = 0, patchVao = 0, patchVbo = 0, skyVao = 0, skyVbo = 0;
  GLsizei groundVertices = 0, patchVertices = 0, skyVertices = 0;
  GLuint shadowFramebuffer = 0, shadowTexture = 0;
  std::vector<ClothMesh> cloths;
  std::vector<ClothSurface> surfaces;    // by cloth index, from setClothSurfaces
  bool surfacesChanged = false;          // the cloths' buffers are rebuilt on the next frame
  std::vector<Part> parts;               // cannon parts of this frame, capacity kept
  std::vector<ColliderModel> colliders;  // by collider index, from setColliderShapes
  Bounds sceneBounds;                    // cloths and cannons of this frame, for the shadow map
  Bounds shadowPatch;                    // where on the ground (x, z) their shadows can fall
  Mat4 viewProjection, lightViewProjection;

  bool build();
  void destroy();
  void createSphereInstances();
  void createShadowMap();

  void syncCloths(const drape::World& world);
  void streamCloths(const drape::World& world);
  void streamSpheres(const drape::World& world, const RenderOptions& options);
  void buildCannons(const drape::World& world);
  void placeColliders(const drape::World& world);
  void drawColliders(const GlProgram& program);
  void addBarrel(const Mat4& frame);
  void addYoke(const Mat4& frame);
  void addStand(const Mat4& frame, float height);
  void computeLight();

  void drawCasters(const GlProgram& program, const GlProgram* checkerProgram, bool wireframe);
  void drawShadowMap(bool wireframe);
  void drawSky(const Camera& camera, float aspect);
  void drawGround(const drape::World& world, const Camera& camera, bool shadows);
  void drawGroundPart(const GlProgram& program, float height, std::array<float, 2> centre,
                      std::array<float, 2> halfSize, const Camera& camera, GLsizei vertices);
  void findShadowPatch(float groundHeight);
  void drawLit(const Camera& camera, bool shadows, bool wireframe);
};

bool Renderer::State::build() {
  if (epoxy_gl_version() < 33) {
    error = "OpenGL 3.3 is needed; the context has " + std::to_string(epoxy_gl_version() / 10) + "." +
            std::to_string(epoxy_gl_version() % 10);
    return false;
  }
  const struct {
    GlProgram* program;
    const char* name;
    const char* vertex;
    const char* fragment;
  } programs[] = {
      {&lit, "lit shader", shaders::kLitVertex, shaders::kLitFragment},
      {&checker, "checker shader", shaders::kCheckerVertex, shaders::kCheckerFragment},
      {&depth, "shadow shader", shaders::kDepthVertex, shaders::kDepthFragment},
      {&ground, "ground shader", shaders::kGroundVertex, shaders::kGroundFragment},
      {&groundUnshadowed, "unshadowed ground shader", shaders::kGroundVertex, shaders::kGroundUnshadowedFragment},
      {&sky, "sky shader", shaders::kSkyVertex, shaders::kSkyFragment},
  };
  for (const auto& p : programs) {
    error = p.program->build(p.name, p.vertex, p.fragment);
    if (!error.empty()) return false;
  }
  sphere.create(sphereMesh(18, 12));  // small on screen; llvmpipe pays per triangle
  cylinder.create(cylinderMesh(16));
  box.create(boxMesh());
  createSphereInstances();
  createGrid(kGroundGrid, groundVao, groundVbo, groundVertices);
  createGrid(kPatchGrid, patchVao, patchVbo, patchVertices);
  createGrid(kSkyGrid, skyVao, skyVbo, skyVertices);
  createShadowMap();
  return true;
}

void Renderer::State::createSphereInstances() {
  glGenVertexArrays(1, &sphereVao);
  glBindVertexArray(sphereVao);
  glBindBuffer(GL_ARRAY_BUFFER, sphere.vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphere.ebo);
  glGenBuffers(1, &instanceBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, kFloatsPerInstance * sizeof(float), nullptr);
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, kFloatsPerInstance * sizeof(float),
                        reinterpret_cast<const void*>(4 * sizeof(float)));
  glVertexAttribDivisor(3, 1);
  glBindVertexArray(0);
}

void Renderer::State::createShadowMap() {
  glGenTextures(1, &shadowTexture);
  glBindTexture(GL_TEXTURE_2D, shadowTexture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  // Linear filtering with compare mode: each lookup is a 2x2 percentage-closer filter.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadowFramebuffer);
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    error = "the shadow framebuffer is incomplete";
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
}

void Renderer::State::destroy() {
  for (ClothMesh& cloth : cloths) cloth.destroy();
  cloths.clear();
  for (ColliderModel& collider : colliders) collider.mesh.destroy();
  colliders.clear();
  sphere.destroy();
  cylinder.destroy();
  box.destroy();
  glDeleteVertexArrays(1, &sphereVao);
  glDeleteBuffers(1, &instanceBuffer);
  glDeleteVertexArrays(1, &groundVao);
  glDeleteBuffers(1, &groundVbo);
  glDeleteVertexArrays(1, &patchVao);
  glDeleteBuffers(1, &patchVbo);
  glDeleteVertexArrays(1, &skyVao);
  glDeleteBuffers(1, &skyVbo);
  glDeleteFramebuffers(1, &shadowFramebuffer);
  glDeleteTextures(1, &shadowTexture);
}

/// Rebuilds the cloth buffers when the world's cloths are not those of the last frame (a new world,
/// another scene). The only allocation of a frame, and only then.
void Renderer::State::syncCloths(const drape::World& world) {
  bool same = !surfacesChanged && int(cloths.size()) == world.clothCount();
  for (int i = 0; same && i < world.clothCount(); ++i) same = cloths[i].fits(world.cloth(world.clothId(i)));
  if (same) return;
  for (ClothMesh& cloth : cloths) cloth.destroy();
  cloths.resize(std::size_t(world.clothCount()));
  for (std::size_t i = 0; i < cloths.size(); ++i)
    cloths[i].create(world.cloth(world.clothId(int(i))), i < surfaces.size() ? &surfaces[i] : nullptr);
  surfacesChanged = false;
}

void Renderer::State::streamCloths(const drape::World& world) {
  syncCloths(world);
  for (int i = 0; i < world.clothCount(); ++i) cloths[i].stream(world.cloth(world.clothId(i)), sceneBounds);
}

void Renderer::State::streamSpheres(const drape::World& world, const RenderOptions& options) {
  const int capacity = world.def().maxSpheres + 1;  // + the highlight marker
  if (capacity != instanceCapacity) {
    instanceCapacity = capacity;
    instances.assign(std::size_t(capacity) * kFloatsPerInstance, 0.0f);
    liveSpheres.assign(std::size_t(world.def().maxSpheres), drape::SphereId{});
    glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances.size() * sizeof(float)), nullptr, GL_STREAM_DRAW);
  }
  auto add = [this](Vec3 centre, float radius, Vec3 colour) {
    float* v = &instances[std::size_t(instanceCount++) * kFloatsPerInstance];
    v[0] = centre.x;
    v[1] = centre.y;
    v[2] = centre.z;
    v[3] = radius;
    v[4] = colour.x;
    v[5] = colour.y;
    v[6] = colour.z;
  };
  instanceCount = 0;
  // Spheres near the cloths and cannons cast shadows too; far ones would spread the shadow map thin.
  Bounds near = sceneBounds;
  if (!near.empty()) near.min -= Vec3{1, 1, 1} * kShadowedSphereReach, near.max += Vec3{1, 1, 1} * kShadowedSphereReach;
  const int live = world.liveSpheres(liveSpheres);
  for (int i = 0; i < live; ++i) {
    const drape::SphereState s = world.sphere(liveSpheres[i]);
    add(s.position, s.radius, s.cannon.isValid() ? kCannonBallColour : kPlacedSphereColour);
    if (near.empty() || drape::Aabb{near.min, near.max}.contains(s.position)) {
      sceneBounds.include(s.position - Vec3{1, 1, 1} * s.radius);
      sceneBounds.include(s.position + Vec3{1, 1, 1} * s.radius);
    }
  }
  if (options.highlightCloth.isValid() && options.highlightParticle >= 0) {
    const drape::ClothView cloth = world.cloth(options.highlightCloth);
    const std::size_t p = std::size_t(options.highlightParticle);
    if (p < cloth.x.size()) add({cloth.x[p], cloth.y[p], cloth.z[p]}, kHighlightRadius, kHighlightColour);
  }
  glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(std::size_t(instanceCount) * kFloatsPerInstance * sizeof(float)),
                  instances.data());
}

/// A cannon: a barrel (tube, muzzle ring, breech knob) turned by yaw and pitch about its trunnions,
/// held by a yoke turned by yaw. A cannon near the ground stands on it (post, base, two wheels); one
/// higher up (a dropper above a net) has only the yoke.
void Renderer::State::buildCannons(const drape::World& world) {
  parts.clear();
  const float groundHeight = world.def().ground ? world.def().ground->height : -1e30f;
  for (int i = 0; i < world.cannonCount(); ++i) {
    const drape::CannonDef& cannon = world.cannon(drape::CannonId{static_cast<std::uint32_t>(i)});
    const Vec3 d = drape::normalize(cannon.direction);
    const float yaw = std::atan2(-d.x, -d.z);
    const float pitch = std::asin(std::clamp(d.y, -1.0f, 1.0f));
    const Vec3 pivot = cannon.position - d * (0.6f * kBarrelLength);
    addBarrel(translation(cannon.position) * rotationY(yaw) * rotationX(pitch));
    addYoke(translation(pivot) * rotationY(yaw));
    const float standHeight = pivot.y - kYokeDepth - groundHeight;
    if (standHeight >= 0.0f && standHeight <= kTallestStand)
      addStand(translation({pivot.x, groundHeight, pivot.z}) * rotationY(yaw), standHeight);
    sceneBounds.include(cannon.position);
    sceneBounds.include(pivot - Vec3{0.0f, standHeight <= kTallestStand ? standHeight : 0.0f, 0.0f});
  }
}

// Barrel frame: origin at the muzzle, -z along the aim. Cylinders run along +y; alongBack turns them
// to +z, towards the breech.
void Renderer::State::addBarrel(const Mat4& frame) {
  const Mat4 alongBack = rotationX(std::numbers::pi_v<float> / 2.0f);
  const float r = kBarrelRadius;
  parts.push_back({&cylinder, frame * alongBack * scaling({r, kBarrelLength, r}), kBarrelColour});
  parts.push_back({&cylinder, frame * alongBack * scaling({r * 1.35f, 0.07f, r * 1.35f}), kBarrelColour});
  parts.push_back({&cylinder,
                   frame * translation({0, 0, 0.75f * kBarrelLength}) * alongBack *
                       scaling({r * 1.2f, 0.25f * kBarrelLength, r * 1.2f}),
                   kBarrelColour});  // reinforced breech end
  parts.push_back(
      {&sphere, frame * translation({0, 0, kBarrelLength}) * scaling(Vec3{1, 1, 1} * (r * 1.25f)), kBarrelColour});
}

// Yoke frame: origin at the trunnions (pivot), turned by yaw only. Two cheeks either side of the
// barrel, a pin through them, and a block underneath.
void Renderer::State::addYoke(const Mat4& frame) {
  const float r = kBarrelRadius;
  const Mat4 acrossX = rotationZ(-std::numbers::pi_v<float> / 2.0f);  // +y -> +x
  for (const float side : {-1.0f, 1.0f})
    parts.push_back({&box,
                     frame * translation({side * (r + 0.035f), -0.5f * kYokeDepth + 0.02f, 0.0f}) *
                         scaling({0.05f, kYokeDepth + 0.04f, 0.22f}),
                     kCarriageColour});
  parts.push_back({&cylinder,
                   frame * translation({-(r + 0.08f), 0, 0}) * acrossX * scaling({0.03f, 2 * r + 0.16f, 0.03f}),
                   kBarrelColour});
  parts.push_back({&box, frame * translation({0, -kYokeDepth + 0.03f, 0}) * scaling({2 * r + 0.12f, 0.06f, 0.24f}),
                   kCarriageColour});
}

// Stand frame: origin on the ground under the pivot, turned by yaw. A post up to the yoke, a base and
// two wheels (cylinders turned from +y to +x).
void Renderer::State::addStand(const Mat4& frame, float height) {
  parts.push_back({&cylinder, frame * scaling({0.05f, height, 0.05f}), kCarriageColour});
  parts.push_back({&box, frame * translation({0, 0.05f, 0}) * scaling({0.5f, 0.1f, 0.7f}), kCarriageColour});
  for (const float side : {-0.3f, 0.3f}) {
    parts.push_back({&cylinder,
                     frame * translation({side, 0.16f, 0.0f}) * rotationZ(-std::numbers::pi_v<float> / 2.0f) *
                         scaling({0.16f, 0.06f, 0.16f}) * translation({0.0f, -0.5f, 0.0f}),
                     kBarrelColour});
  }
}

/// Places the colliders the world has where it has them; the bounded ones of a modest size are
/// fitted into the shadow map with the cloths and cannons.
void Renderer::State::placeColliders(const drape::World& world) {
  const std::size_t count = std::min(colliders.size(), std::size_t(world.colliderCount()));
  for (std::size_t i = 0; i < colliders.size(); ++i) {
    ColliderModel& collider = colliders[i];
    collider.placed = i < count;
    if (!collider.placed) continue;
    const drape::Transform pose = world.collider(drape::ColliderId{static_cast<std::uint32_t>(i)}).transform;
    collider.model = placement(pose);
    if (collider.reach >= 0.0f && collider.reach <= kShadowedColliderReach) {
      sceneBounds.include(pose.position - Vec3{1, 1, 1} * collider.reach);
      sceneBounds.include(pose.position + Vec3{1, 1, 1} * collider.reach);
    }
  }
}

/// The placed colliders with program (lit or depth): solids with their back faces culled, planes
/// and meshes (which may be open, a sheet) with both faces lit alike.
void Renderer::State::drawColliders(const GlProgram& program) {
  glVertexAttrib3f(3, kColliderColour.x, kColliderColour.y, kColliderColour.z);
  program.set("uBackColour", kColliderColour);
  program.set("uShininess", 16.0f);
  for (const ColliderModel& collider : colliders) {
    if (!collider.placed) continue;
    program.set("uModel", collider.model);
    program.set("uTwoSided", collider.closed ? 0 : 1);
    if (collider.closed)
      glEnable(GL_CULL_FACE);
    else
      glDisable(GL_CULL_FACE);
    glBindVertexArray(collider.mesh.vao);
    glDrawElements(GL_TRIANGLES, collider.mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glEnable(GL_CULL_FACE);
}

/// An orthographic sun camera that covers this frame's cloths and cannons.
void Renderer::State::computeLight() {
  Vec3 centre{0.0f, 1.0f, 0.0f};
  float radius = 5.0f;
  if (!sceneBounds.empty()) {
    centre = (sceneBounds.min + sceneBounds.max) * 0.5f;
    radius = std::max(1.0f, 0.5f * drape::length(sceneBounds.max - sceneBounds.min) + 0.5f);
  }
  const float distance = radius + 10.0f;
  const Camera sun{centre + kSunDirection * distance, centre, 45.0f};
  lightViewProjection = orthographic(radius, distance - radius - 1.0f, distance + radius + 1.0f) * viewMatrix(sun);
}

/// The casters' box and its shadow on the ground: each corner moved along the sunlight down to the
/// ground, as an x-z rectangle (y unused), with a margin for the soft edge.
void Renderer::State::findShadowPatch(float groundHeight) {
  shadowPatch = {};
  if (sceneBounds.empty()) return;
  const float lowest = std::max(sceneBounds.min.y, groundHeight);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{corner & 1 ? sceneBounds.max.x : sceneBounds.min.x, corner & 2 ? sceneBounds.max.y : lowest,
                 corner & 4 ? sceneBounds.max.z : sceneBounds.min.z};
    const float drop = std::max(p.y - groundHeight, 0.0f) / kSunDirection.y;
    shadowPatch.include(p);
    shadowPatch.include(p - kSunDirection * drop);
  }
  shadowPatch.min -= Vec3{0.5f, 0.0f, 0.5f};
  shadowPatch.max += Vec3{0.5f, 0.0f, 0.5f};
}

/// The cloths, spheres, cannons and colliders with program; checkered cloths with checkerProgram
/// instead when it is given (the lit pass; the shadow pass draws everything with its depth program).
void Renderer::State::drawCasters(const GlProgram& program, const GlProgram* checkerProgram, bool wireframe) {
  glVertexAttrib4f(2, 0.0f, 0.0f, 0.0f, 1.0f);
  glDisable(GL_CULL_FACE);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  for (const bool checkered : {false, true}) {
    const GlProgram& clothProgram = checkered && checkerProgram != nullptr ? *checkerProgram : program;
    clothProgram.use();
    clothProgram.set("uModel", Mat4{});
    clothProgram.set("uTwoSided", 1);
    clothProgram.set("uShininess", 12.0f);
    for (std::size_t i = 0; i < cloths.size(); ++i) {
      if ((cloths[i].checkerSquares > 0) != checkered) continue;
      const Vec3 front = kClothColours[i % std::size(kClothColours)];
      glVertexAttrib3f(3, front.x, front.y, front.z);
      clothProgram.set("uFrontColour", front);
      clothProgram.set("uBackColour", backColour(front));
      clothProgram.set("uSquares", float(cloths[i].checkerSquares));
      glBindVertexArray(cloths[i].vao);
      glDrawElements(GL_TRIANGLES, cloths[i].indexCount, GL_UNSIGNED_INT, nullptr);
    }
  }
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  program.use();
  program.set("uModel", Mat4{});
  program.set("uTwoSided", 0);
  program.set("uShininess", 48.0f);
  glEnable(GL_CULL_FACE);
  if (instanceCount > 0) {
    glBindVertexArray(sphereVao);
    glDrawElementsInstanced(GL_TRIANGLES, sphere.indexCount, GL_UNSIGNED_INT, nullptr, instanceCount);
  }
  for (const Part& part : parts) {
    program.set("uModel", part.model);
    glVertexAttrib3f(3, part.colour.x, part.colour.y, part.colour.z);
    glBindVertexArray(part.mesh->vao);
    glDrawElements(GL_TRIANGLES, part.mesh->indexCount, GL_UNSIGNED_INT, nullptr);
  }
  drawColliders(program);
  glBindVertexArray(0);
}

void Renderer::State::drawShadowMap(bool wireframe) {
  GLint previous = 0, viewport[4] = {};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer);
  glViewport(0, 0, kShadowMapSize, kShadowMapSize);
  glClear(GL_DEPTH_BUFFER_BIT);
  // Slope-scaled offset keeps lit surfaces from shadowing themselves (acne).
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  depth.use();
  depth.set("uLightViewProjection", lightViewProjection);
  drawCasters(depth, nullptr, wireframe);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void Renderer::State::drawSky(const Camera& camera, float aspect) {
  const Vec3 back = drape::normalize(camera.position - camera.target);
  Vec3 right = drape::cross(Vec3{0.0f, 1.0f, 0.0f}, back);
  right = drape::lengthSquared(right) < 1e-12f ? Vec3{1.0f, 0.0f, 0.0f} : drape::normalize(right);
  const Vec3 up = drape::cross(back, right);
  const float halfHeight = std::tan(0.5f * camera.fovDegrees * std::numbers::pi_v<float> / 180.0f);
  glDepthFunc(GL_LEQUAL);  // the sky is at depth 1: only where nothing was drawn
  glDepthMask(GL_FALSE);
  sky.use();
  sky.set("uRight", right * (halfHeight * aspect));
  sky.set("uUp", up * halfHeight);
  sky.set("uForward", -back);
  sky.set("uHorizonColour", kHorizonColour);
  glBindVertexArray(skyVao);
  glDrawArrays(GL_TRIANGLES, 0, skyVertices);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

/// The ground is drawn in two parts: the patch where shadows can fall, with the shadow lookup, then
/// everything with the cheaper unshadowed program, pushed back by a polygon offset so that it fails
/// the depth test where the patch was drawn. In a software rasteriser the lookup is a third of the
/// ground's cost, and the patch is usually a small part of what the camera sees.
void Renderer::State::drawGround(const drape::World& world, const Camera& camera, bool shadows) {
  if (!world.def().ground) return;
  const float height = world.def().ground->height;
  glDisable(GL_CULL_FACE);
  if (shadows && !shadowPatch.empty()) {
    const Vec3 centre = (shadowPatch.min + shadowPatch.max) * 0.5f, half = (shadowPatch.max - shadowPatch.min) * 0.5f;
    glBindVertexArray(patchVao);
    drawGroundPart(ground, height, {centre.x, centre.z}, {half.x, half.z}, camera, patchVertices);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 4.0f);
  }
  glBindVertexArray(groundVao);
  drawGroundPart(groundUnshadowed, height, {camera.target.x, camera.target.z}, {kGroundExtent, kGroundExtent}, camera,
                 groundVertices);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::State::drawGroundPart(const GlProgram& program, float height, std::array<float, 2> centre,
                                     std::array<float, 2> halfSize, const Camera& camera, GLsizei vertices) {
  program.use();
  program.set("uHeight", height);
  glUniform2f(program.uniform("uExtent"), halfSize[0], halfSize[1]);
  glUniform2f(program.uniform("uCentre"), centre[0], centre[1]);
  program.set("uViewProjection", viewProjection);
  program.set("uLightViewProjection", lightViewProjection);
  program.set("uSunDirection", kSunDirection);
  program.set("uEye", camera.position);
  program.set("uShadowMap", 0);
  program.set("uShadows", 1);
  program.set("uShadowTexel", 1.0f / kShadowMapSize);
  program.set("uHorizonColour", kHorizonColour);
  glDrawArrays(GL_TRIANGLES, 0, vertices);
}

void Renderer::State::drawLit(const Camera& camera, bool shadows, bool wireframe) {
  for (const GlProgram* program : {&checker, &lit}) {
    program->use();
    program->set("uViewProjection", viewProjection);
    program->set("uLightViewProjection", lightViewProjection);
    program->set("uSunDirection", kSunDirection);
    program->set("uEye", camera.position);
    program->set("uShadowMap", 0);
    program->set("uShadows", shadows ? 1 : 0);
    program->set("uShadowTexel", 1.0f / kShadowMapSize);
  }
  drawCasters(lit, &checker, wireframe);
}

Renderer::Renderer() : state_(std::make_unique<State>()) { state_->build(); }  // failures land in error()

Renderer::~Renderer() {
  if (epoxy_gl_version() >= 33) state_->destroy();
}

const std::string& Renderer::error() const { return state_->error; }

void Renderer::setClothSurfaces(std::vector<ClothSurface> surfaces) {
  state_->surfaces = std::move(surfaces);
  state_->surfacesChanged = true;
}

void Renderer::setColliderShapes(std::span<const drape::ColliderShape> shapes) {
  State& s = *state_;
  if (!s.error.empty()) return;
  for (ColliderModel& collider : s.colliders) collider.mesh.destroy();
  s.colliders.assign(shapes.size(), ColliderModel{});
  for (std::size_t i = 0; i < shapes.size(); ++i) s.colliders[i].create(shapes[i]);
}

FrameStats Renderer::draw(const drape::World& world, const Camera& camera, int width, int height,
                          const RenderOptions& options) {
  FrameStats stats;
  State& s = *state_;
  if (!s.error.empty() || width <= 0 || height <= 0) return stats;
  const float aspect = float(width) / float(height);
  s.sceneBounds = {};
  s.streamCloths(world);
  s.buildCannons(world);
  s.placeColliders(world);
  s.streamSpheres(world, options);
  s.computeLight();
  s.findShadowPatch(world.def().ground ? world.def().ground->height : 0.0f);
  s.viewProjection = projectionMatrix(camera, aspect, kNearPlane, kFarPlane) * viewMatrix(camera);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  if (options.shadows) s.drawShadowMap(options.wireframe);
  glViewport(0, 0, width, height);
  // No colour clear: the sky, drawn last, covers every pixel nothing else did.
  glClear(GL_DEPTH_BUFFER_BIT);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.shadowTexture);
  // Front to back, sky last at the far plane: hidden pixels fail the depth test before shading, which
  // matters when the rasteriser is software (llvmpipe).
  s.drawLit(camera, options.shadows, options.wireframe);
  s.drawGround(world, camera, options.shadows);
  s.drawSky(camera, aspect);
  glDisable(GL_CULL_FACE);

  for (const ClothMesh& cloth : s.cloths) stats.triangles += cloth.indexCount / 3;
  stats.spheres = s.instanceCount;
  stats.cannons = world.cannonCount();
  for (const ColliderModel& collider : s.colliders) stats.colliders += collider.placed ? 1 : 0;
  return stats;
}

std::string Renderer::rendererName() {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

}  // namespace drape_render
