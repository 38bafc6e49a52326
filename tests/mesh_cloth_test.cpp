// Cloth from triangle meshes: the links built from the triangles, the mesh cleaned (welded, degenerate
// and repeated triangles dropped, non-manifold edges and separate pieces simulated), masses by area,
// tethers measured along the surface, spheres caught, and the same bytes for any vertex order,
// thread count and SIMD level.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>

#include "drape/drape.h"
#include "mesh_shapes.h"
#include "test_support.h"

namespace drape {
namespace {

using mesh_shapes::bentStrip;
using mesh_shapes::discMesh;
using mesh_shapes::discRim;
using mesh_shapes::gridMesh;
using test::lowestParticle;
using test::makeWorldDef;
using test::particle;

// Where vertex v of the definition is now.
Vec3 vertexNow(const ClothView& view, std::uint32_t v) { return particle(view, view.vertexParticle[v]); }

// The largest |l - r| / r over the mesh's edges, r measured in the definition.
float largestEdgeStretch(const MeshClothDef& def, const ClothView& view) {
  float largest = 0.0f;
  for (std::size_t t = 0; t < def.triangles.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = def.triangles[t + e], b = def.triangles[t + (e + 1) % 3];
      const float rest = length(def.positions[b] - def.positions[a]);
      const float now = length(vertexNow(view, b) - vertexNow(view, a));
      largest = std::max(largest, std::fabs(now - rest) / rest);
    }
  }
  return largest;
}

// Every vertex's position, x y z one after another, in the definition's order.
std::vector<float> vertexPositions(const World& world, ClothId id) {
  const ClothView view = world.cloth(id);
  std::vector<float> out;
  for (std::uint32_t v = 0; v < view.vertexParticle.size(); ++v) {
    const Vec3 p = vertexNow(view, v);
    out.insert(out.end(), {p.x, p.y, p.z});
  }
  return out;
}

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

std::vector<float> hangAndRecord(const MeshClothDef& def, int steps, int threads = 1) {
  WorldDef worldDef = makeWorldDef(10, 1);
  worldDef.threads = threads;
  World world(worldDef);
  const ClothId id = world.addCloth(def);
  for (int s = 0; s < steps; ++s) world.step();
  return vertexPositions(world, id);
}

TEST(MeshCloth, AGridMeshHasTheGridsThreeFamilies) {
  // On a triangulated n x n grid: an edge per side and per cell diagonal (structural); across each
  // diagonal, the cell's other diagonal (shear); across each inner side, the two vertices opposite it,
  // a row or column apart on either side (bend), once however many sides have the same pair.
  constexpr int n = 9;
  const MeshClothDef def = gridMesh(n, 1.0f, 1.0f);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> opposite;  // side -> corners
  for (std::size_t t = 0; t < def.triangles.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = def.triangles[t + e], b = def.triangles[t + (e + 1) % 3],
                          c = def.triangles[t + (e + 2) % 3];
      opposite[{std::min(a, b), std::max(a, b)}].push_back(c);
    }
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> bend;
  for (const auto& [side, corners] : opposite) {
    const bool diagonal = side.first % n != side.second % n && side.first / n != side.second / n;
    if (corners.size() == 2 && !diagonal)
      bend.insert({std::min(corners[0], corners[1]), std::max(corners[0], corners[1])});
  }
  World world(makeWorldDef());
  const ClothCounts counts = world.clothCounts(world.addCloth(def));
  const int cells = (n - 1) * (n - 1);
  EXPECT_EQ(counts.particles, n * n);
  EXPECT_EQ(counts.constraints[0], 2 * n * (n - 1) + cells);
  EXPECT_EQ(counts.constraints[1], cells);
  EXPECT_EQ(counts.constraints[2], static_cast<int>(bend.size()));
  EXPECT_GT(bend.size(), static_cast<std::size_t>(cells / 2));
}

TEST(MeshCloth, AHangingMeshKeepsItsEdgesAtTheirLengthAndHangsBelowItsPins) {
  const MeshClothDef def = gridMesh(24, 1.0f, 2.0f);
  World world(makeWorldDef(10, 2));
  const ClothId id = world.addCloth(def);
  float worst = 0.0f;
  for (int s = 0; s < 180; ++s) {
    world.step();
    if (s >= 60) worst = std::max(worst, largestEdgeStretch(def, world.cloth(id)));
  }
  const ClothView view = world.cloth(id);
  // Pins do not move; tethers keep the stretch of a cloth hung by two corners to a few per cent
  // at 10 sweeps (the built-in grid's curtain: 1 to 3 %).
  for (std::uint32_t pin : def.pinned) EXPECT_EQ(vertexNow(view, pin), def.positions[pin]);
  EXPECT_LT(worst, 0.05f);
  EXPECT_LT(lowestParticle(view), def.positions[0].y - 0.9f);  // it hangs: the far edge came down
  EXPECT_GT(lowestParticle(view), def.positions[0].y - 1.0f * (1.0f + 0.05f) * std::sqrt(2.0f) - 0.01f);
}

TEST(MeshCloth, TheVertexOrderOfTheFileDoesNotChangeTheSimulation) {
  // The library orders particles by position, so a shuffled file simulates to the same bytes.
  const MeshClothDef def = discMesh(10, 1.0f, 1.0f);
  MeshClothDef pinned = def;
  pinned.pinned = discRim(10);
  const MeshClothDef shuffled = mesh_shapes::shuffled(pinned, 7);
  const std::vector<float> a = hangAndRecord(pinned, 60);
  const std::vector<float> b = hangAndRecord(shuffled, 60);
  // Vertex k of the shuffled mesh is vertex order[k] of the original: compare by position at rest.
  ASSERT_EQ(a.size(), b.size());
  std::vector<float> reordered(b.size());
  std::vector<std::uint32_t> original(def.positions.size());
  for (std::uint32_t k = 0; k < shuffled.positions.size(); ++k) {
    for (std::uint32_t v = 0; v < def.positions.size(); ++v) {
      if (def.positions[v] == shuffled.positions[k]) original[k] = v;
    }
  }
  for (std::uint32_t k = 0; k < shuffled.positions.size(); ++k)
    for (int c = 0; c < 3; ++c) reordered[3 * original[k] + c] = b[3 * k + c];
  EXPECT_TRUE(sameBytes(a, reordered));
}

TEST(MeshCloth, ATriangleSoupIsWeldedIntoTheSameCloth) {
  const MeshClothDef indexed = gridMesh(12, 1.0f, 2.0f);
  const MeshClothDef soup = mesh_shapes::soup(indexed);
  World world(makeWorldDef());
  EXPECT_EQ(world.clothCounts(world.addCloth(soup)).particles, 12 * 12);
  // Each copy of a vertex is the same particle, and the cloth moves as the indexed one does.
  const std::vector<float> a = hangAndRecord(indexed, 30);
  const std::vector<float> b = hangAndRecord(soup, 30);
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const std::uint32_t v = indexed.triangles[t], copy = soup.triangles[t];
    for (int c = 0; c < 3; ++c) ASSERT_EQ(a[3 * v + c], b[3 * copy + c]) << "vertex " << v;
  }
}

TEST(MeshCloth, WeldingJoinsVerticesCloserThanTheWeldDistanceOnly) {
  MeshClothDef def = gridMesh(3, 1.0f, 1.0f);
  def.positions.push_back(def.positions[4] + Vec3{4e-7f, 0.0f, 0.0f});  // vertex 9, beside the centre
  def.positions.push_back(def.positions[8] + Vec3{0.0f, 0.0f, 0.01f});  // vertex 10, 1 cm from a corner
  def.positions.push_back({5.0f, 5.0f, 5.0f});                          // vertex 11, in no triangle
  def.triangles.insert(def.triangles.end(), {9u, 5u, 10u});
  World world(makeWorldDef());
  const ClothId id = world.addCloth(def);
  const ClothView view = world.cloth(id);
  EXPECT_EQ(view.vertexParticle[9], view.vertexParticle[4]);
  EXPECT_NE(view.vertexParticle[10], view.vertexParticle[8]);
  EXPECT_EQ(view.vertexParticle[11], kNoParticle);
  EXPECT_EQ(world.clothCounts(id).particles, 10);
  def.weldDistance = 0.02f;  // now the corner is welded too, and the extra triangle has no area left
  World wider(makeWorldDef());
  const ClothView weldedView = wider.cloth(wider.addCloth(def));
  EXPECT_EQ(weldedView.vertexParticle[10], weldedView.vertexParticle[8]);
  EXPECT_EQ(weldedView.x.size(), 9u);
}

TEST(MeshCloth, DegenerateAndRepeatedTrianglesAreDropped) {
  MeshClothDef def = gridMesh(4, 1.0f, 1.0f);
  const std::size_t triangles = def.triangles.size() / 3;
  def.triangles.insert(def.triangles.end(), {0u, 0u, 1u});  // a repeated corner
  def.triangles.insert(def.triangles.end(), {0u, 1u, 2u});  // three corners on a line: no area
  def.triangles.insert(def.triangles.end(), {def.triangles[2], def.triangles[1], def.triangles[0]});  // a repeat
  World world(makeWorldDef());
  const ClothView view = world.cloth(world.addCloth(def));
  EXPECT_EQ(view.triangles.size() / 3, triangles);
}

TEST(MeshCloth, ANonManifoldEdgeIsLinkedAcrossEveryPairOfItsTriangles) {
  // Three fins on one edge (a "book"): one structural link on the spine, a link between each pair of
  // fin tips. Hung by its spine, it keeps its shape.
  MeshClothDef def;
  def.positions = {{0.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {0.5f, 0.5f, 0.0f}, {0.5f, 1.0f, 0.5f}, {0.5f, 1.4f, -0.3f}};
  def.triangles = {0, 1, 2, 0, 1, 3, 0, 1, 4};
  def.pinned = {0, 1};
  World world(makeWorldDef(20));
  const ClothId id = world.addCloth(def);
  const ClothCounts counts = world.clothCounts(id);
  EXPECT_EQ(counts.constraints[0], 7);                          // 1 spine + 2 sides per fin
  EXPECT_EQ(counts.constraints[1] + counts.constraints[2], 3);  // one per pair of fins
  for (int s = 0; s < 120; ++s) world.step();
  const ClothView view = world.cloth(id);
  EXPECT_LT(largestEdgeStretch(def, view), 0.01f);
  for (std::uint32_t a : {2u, 3u, 4u}) {
    for (std::uint32_t b : {2u, 3u, 4u}) {
      if (a >= b) continue;
      const float rest = length(def.positions[b] - def.positions[a]);
      EXPECT_NEAR(length(vertexNow(view, b) - vertexNow(view, a)), rest, 0.01f * rest) << a << "-" << b;
    }
  }
}

TEST(MeshCloth, SeparatePiecesAreOneClothEachPieceWithItsOwnMotion) {
  // Two squares that do not touch: the pinned one hangs, the free one falls as a body in free fall,
  // links and all: Verlet's parabola from rest, a drop of g t (t + h) / 2 after time t in steps of h.
  MeshClothDef def = gridMesh(6, 1.0f, 3.0f);
  const MeshClothDef other = gridMesh(6, 1.0f, 1.0f);
  const auto offset = static_cast<std::uint32_t>(def.positions.size());
  for (Vec3 p : other.positions) def.positions.push_back(p + Vec3{3.0f, 0.0f, 0.0f});
  for (std::uint32_t v : other.triangles) def.triangles.push_back(v + offset);
  WorldDef worldDef = makeWorldDef();
  worldDef.damping = 0.0f;
  World world(worldDef);
  const ClothId id = world.addCloth(def);
  constexpr int kSteps = 30;
  for (int s = 0; s < kSteps; ++s) world.step();
  const ClothView view = world.cloth(id);
  const double t = kSteps * worldDef.timestep;
  const double expected = 0.5 * 9.81 * t * (t + worldDef.timestep);
  for (std::uint32_t v = offset; v < def.positions.size(); ++v) {
    EXPECT_NEAR(def.positions[v].y - vertexNow(view, v).y, expected, 1e-5 * expected) << "vertex " << v;
  }
  for (std::uint32_t pin : {0u, 5u}) EXPECT_EQ(vertexNow(view, pin), def.positions[pin]);
}

TEST(MeshCloth, MassIsSpreadByAreaAndAddsUpToTheClothsMass) {
  MeshClothDef def = gridMesh(5, 1.0f, 1.0f);
  def.pinned.clear();
  def.mass = 2.0f;
  World world(makeWorldDef());
  const ClothView view = world.cloth(world.addCloth(def));
  double total = 0.0;
  for (float w : view.inverseMass) total += 1.0 / w;
  EXPECT_NEAR(total, 2.0, 1e-5);
  // The diagonals alternate, so an inner vertex is a corner of 8 or 4 of the 32 triangles of equal
  // area, and a corner of the cloth of 2 or 1.
  const double triangle = 2.0 / 32.0;
  EXPECT_NEAR(1.0 / view.inverseMass[view.vertexParticle[12]], triangle * 8 / 3.0, 1e-6);  // centre: 8
  EXPECT_NEAR(1.0 / view.inverseMass[view.vertexParticle[7]], triangle * 4 / 3.0, 1e-6);   // (2, 1): 4
  EXPECT_NEAR(1.0 / view.inverseMass[view.vertexParticle[0]], triangle * 2 / 3.0, 1e-6);   // (0, 0): 2
  // Given masses win, welded vertices add up.
  def.vertexMasses.assign(def.positions.size(), 0.5f);
  World weighted(makeWorldDef());
  const ClothView weightedView = weighted.cloth(weighted.addCloth(def));
  for (float w : weightedView.inverseMass) EXPECT_FLOAT_EQ(w, 2.0f);
}

TEST(MeshCloth, TethersAreMeasuredAlongTheSurfaceSoACurvedClothIsNotPulledFlat) {
  // A quarter cylinder pinned along one straight edge, with no gravity: at rest nothing pulls it.
  // A tether measured through the air (the chord) would be 10 % shorter than the arc and drag the far
  // edge towards the pins.
  MeshClothDef def = bentStrip(24, 6, 1.0f, 0.5f);
  for (std::uint32_t j = 0; j < 6; ++j) def.pinned.push_back(j * 24);
  WorldDef worldDef = makeWorldDef(10, 1);
  worldDef.gravity = {};
  World world(worldDef);
  const ClothId id = world.addCloth(def);
  for (int s = 0; s < 30; ++s) world.step();
  const ClothView view = world.cloth(id);
  float moved = 0.0f;
  for (std::uint32_t v = 0; v < def.positions.size(); ++v)
    moved = std::max(moved, length(vertexNow(view, v) - def.positions[v]));
  EXPECT_LT(moved, 1e-5f);
  // With gravity it hangs, and the tethers (2 layers: the two ends of the pinned edge are one group)
  // still hold its stretch down: without them this strip stretches 17 to 18 % at 10 sweeps, with
  // them it stays within 7 % (how close depends on the order of the constraints, which the
  // colouring sets), so 8 % tells the two apart.
  auto hungStretch = [&](bool tethers) {
    MeshClothDef hung = def;
    hung.tethers = tethers;
    World falling(makeWorldDef(10, 1));
    const ClothId fallingId = falling.addCloth(hung);
    for (int s = 0; s < 120; ++s) falling.step();
    return largestEdgeStretch(hung, falling.cloth(fallingId));
  };
  EXPECT_LT(hungStretch(true), 0.08f);
  EXPECT_GT(hungStretch(false), 0.12f);
}

TEST(MeshCloth, AGridMeshHungByItsCornersIsHeldByItsTethersAsTheBuiltInGridIs) {
  // Tethers measured along edges zigzag (up to 8 % longer than the straight way on a flat grid),
  // which left a 256 x 256 mesh curtain stretching 400 % at 10 sweeps where the built-in grid
  // stretches 0.1 %; measured straight across triangles (the source unfolded into each triangle's
  // plane) they are as tight as the grid's.
  constexpr int kN = 96;
  WorldDef worldDef = makeWorldDef(10, 1);
  World grid(worldDef), mesh(worldDef);
  ClothDef gridDef = test::makeCurtain(kN, 2.0f, 2.0f, PinPattern::FirstRowEnds);
  gridDef.bend.enabled = false;
  MeshClothDef meshDef = gridMesh(kN, 2.0f, 2.0f);
  meshDef.bend.enabled = false;
  const ClothId gridId = grid.addCloth(gridDef), meshId = mesh.addCloth(meshDef);
  for (int s = 0; s < 120; ++s) {
    grid.step();
    mesh.step();
  }
  // The built-in grid, vertex j * kN + i at particle j * kN + i, measured as a mesh.
  const ClothView gridView = grid.cloth(gridId);
  float gridStretch = 0.0f;
  for (std::size_t t = 0; t < meshDef.triangles.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = meshDef.triangles[t + e], b = meshDef.triangles[t + (e + 1) % 3];
      const float rest = length(meshDef.positions[b] - meshDef.positions[a]);
      gridStretch =
          std::max(gridStretch, std::fabs(length(particle(gridView, b) - particle(gridView, a)) - rest) / rest);
    }
  }
  const float meshStretch = largestEdgeStretch(meshDef, mesh.cloth(meshId));
  EXPECT_LT(gridStretch, 1e-3f);
  EXPECT_LT(meshStretch, 3.0f * gridStretch + 1e-4f);
}

TEST(MeshCloth, ADiscPinnedAtItsRimHoldsABallDroppedOnIt) {
  MeshClothDef def = discMesh(16, 1.0f, 1.0f);
  def.pinned = discRim(16);
  def.mass = 0.5f;
  World world(makeWorldDef(10, 2));
  const ClothId id = world.addCloth(def);
  SphereDef ball;
  ball.position = {0.1f, 2.0f, 0.05f};
  ball.radius = 0.1f;
  ball.mass = 1.0f;
  const SphereId sphere = world.addSphere(ball);
  float lowest = 10.0f;
  for (int s = 0; s < 240; ++s) {
    world.step();
    lowest = std::min(lowest, world.sphere(sphere).position.y);
  }
  const SphereState state = world.sphere(sphere);
  const ClothView view = world.cloth(id);
  EXPECT_GT(lowest, lowestParticle(view) - 1e-3f);                          // never below the cloth's lowest point
  EXPECT_LT(length(state.velocity), 0.2f);                                  // caught: it comes to rest in the disc
  EXPECT_LT(state.position.y, 1.0f + ball.radius + def.thickness + 0.02f);  // resting on it
  EXPECT_LT(largestEdgeStretch(def, view), 0.1f);
}

std::uint64_t hashOf(const std::vector<float>& values) {
  std::uint64_t hash = 1469598103934665603ull;
  for (float v : values) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    hash = (hash ^ bits) * 1099511628211ull;
  }
  return hash;
}

// A disc of 37,297 particles (large enough to be split between 3 threads) with a ball falling
// through its middle, after `steps` steps.
std::uint64_t largeDiscHash(int threads, SimdLevel level, int steps) {
  const SimdLevel previous = simdLevel();
  setSimdLevel(level);
  MeshClothDef def = discMesh(111, 2.0f, 1.0f);
  def.pinned = discRim(111);
  WorldDef worldDef = makeWorldDef(8, 1);
  worldDef.threads = threads;
  World world(worldDef);
  const ClothId id = world.addCloth(def);
  SphereDef ball;
  ball.position = {0.2f, 1.5f, 0.1f};
  ball.velocity = {0.0f, -8.0f, 0.0f};
  ball.radius = 0.15f;
  ball.mass = 2.0f;
  world.addSphere(ball);
  for (int s = 0; s < steps; ++s) world.step();
  setSimdLevel(previous);
  return hashOf(vertexPositions(world, id));
}

TEST(DeterminismHash, AMeshClothSplitBetweenThreadsIsTheSameBytesForEveryThreadCountAndSimdLevel) {
  // 10 steps: the ball reaches the disc in the 4th, and the threads share every step.
  const std::uint64_t reference = largeDiscHash(1, SimdLevel::Scalar, 10);
  for (const SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
    if (static_cast<int>(level) > static_cast<int>(detectedSimdLevel())) continue;
    for (int threads : {1, 2, 3}) {
      EXPECT_EQ(largeDiscHash(threads, level, 10), reference) << simdLevelName(level) << ", " << threads << " threads";
    }
  }
}

// A horizontal strip of `columns` x 5 vertices 5 cm apart, along x from x = 0, at height 1, clamped
// by its first two columns: a cantilever.
constexpr int kStripRows = 5;
MeshClothDef cantilever(int columns) {
  MeshClothDef def;
  for (int j = 0; j < kStripRows; ++j)
    for (int i = 0; i < columns; ++i)
      def.positions.push_back({0.05f * static_cast<float>(i), 1.0f, 0.05f * static_cast<float>(j)});
  for (int j = 0; j + 1 < kStripRows; ++j) {
    for (int i = 0; i + 1 < columns; ++i) {
      const auto p = static_cast<std::uint32_t>(j * columns + i), q = p + static_cast<std::uint32_t>(columns);
      def.triangles.insert(def.triangles.end(), {p, p + 1, q + 1, p, q + 1, q});
    }
  }
  for (int j = 0; j < kStripRows; ++j)
    for (int i = 0; i < 2; ++i) def.pinned.push_back(static_cast<std::uint32_t>(j * columns + i));
  def.mass = 0.1f;
  return def;
}

// How far the free end of a cantilever sags below its clamp once settled, metres.
float cantileverSag(const MeshClothDef& def, int columns) {
  WorldDef worldDef = makeWorldDef(10, 2);
  worldDef.damping = 4.0f;  // so that it settles
  World world(worldDef);
  const ClothId id = world.addCloth(def);
  for (int s = 0; s < 240; ++s) world.step();
  const ClothView view = world.cloth(id);
  float sag = 0.0f;
  for (int j = 0; j < kStripRows; ++j)
    sag = std::max(sag, 1.0f - vertexNow(view, static_cast<std::uint32_t>(j * columns + columns - 1)).y);
  return sag;
}

TEST(MeshCloth, DihedralBendingHoldsACantileverOutAsItsComplianceAllows) {
  // A 25 cm strip, 20 cm free: the sweeps pass the clamp's moment along one hinge at a time, so at 10
  // sweeps a strip of a few hinges is held as its angles' stiffness says (a 1 m one, of 19, sags to
  // 0.84 m, against 0.95 m limp: it would need more sweeps).
  constexpr int kColumns = 6;
  MeshClothDef limp = cantilever(kColumns);
  limp.bend.enabled = false;
  MeshClothDef links = cantilever(kColumns), stiff = limp, soft = limp;
  stiff.bendModel = soft.bendModel = BendModel::Dihedral;
  stiff.bend = {true, 1.0f, 1e-5f};
  soft.bend = {true, 1.0f, 10.0f};  // radians per newton-metre: the strip's torques are ~0.01 N m
  const float limpSag = cantileverSag(limp, kColumns), stiffSag = cantileverSag(stiff, kColumns);
  const float softSag = cantileverSag(soft, kColumns), linksSag = cantileverSag(links, kColumns);
  EXPECT_GT(limpSag, 0.18f);  // without bending it hangs from its clamp: 0.2 m down
  EXPECT_LT(stiffSag, 0.1f * limpSag);
  EXPECT_GT(softSag, 3.0f * stiffSag);
  EXPECT_LT(softSag, 0.6f * limpSag);
  // Bend links across the edges resist folding far less (they are nearly aligned with the strip).
  EXPECT_GT(linksSag, 5.0f * stiffSag);
}

TEST(MeshCloth, ACompliantDihedralHingeTurnsByComplianceTimesTorque) {
  // Two triangles on a hinge along the z axis, one wing pinned, the other's free corner (1 kg) 1 m
  // from the axis. Gravity turns that wing down by phi until the hinge's angle, XPBD's
  // C = compliance * torque, balances gravity's torque m g r cos(phi): phi = compliance m g cos(phi).
  MeshClothDef def;
  def.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {-1.0f, 0.0f, 0.5f}, {1.0f, 0.0f, 0.5f}};
  def.triangles = {0, 1, 2, 1, 0, 3};
  def.pinned = {0, 1, 2};
  def.vertexMasses = {1.0f, 1.0f, 1.0f, 1.0f};
  def.tethers = false;
  def.bendModel = BendModel::Dihedral;
  for (const float compliance : {0.02f, 0.05f, 0.1f}) {
    def.bend = {true, 1.0f, compliance};
    WorldDef worldDef = makeWorldDef(20, 4);
    worldDef.damping = 3.0f;
    World world(worldDef);
    const ClothId id = world.addCloth(def);
    for (int s = 0; s < 600; ++s) world.step();
    const Vec3 tip = vertexNow(world.cloth(id), 3);
    const double turned = std::atan2(-tip.y, tip.x);
    double expected = 0.0;
    for (int k = 0; k < 50; ++k) expected = compliance * 9.81 * std::cos(expected);  // a contraction: converges
    EXPECT_NEAR(turned, expected, 0.01 * expected) << "compliance " << compliance;
    EXPECT_NEAR(std::hypot(tip.x, tip.y), 1.0f, 1e-4f);  // the wing keeps its shape
  }
}

TEST(MeshCloth, DihedralBendingAddsNothingInThePlaneOfAFlatCloth) {
  // A curtain hanging in its own plane never folds: every hinge stays at its rest angle, so the
  // cloth moves exactly as without bending, and the hinges are counted as its bend constraints.
  MeshClothDef none = gridMesh(16, 1.0f, 2.0f);
  none.bend.enabled = false;
  MeshClothDef dihedral = none;
  dihedral.bend.enabled = true;
  dihedral.bendModel = BendModel::Dihedral;
  World a(makeWorldDef(10, 1)), b(makeWorldDef(10, 1));
  const ClothId ia = a.addCloth(none), ib = b.addCloth(dihedral);
  for (int s = 0; s < 60; ++s) {
    a.step();
    b.step();
  }
  EXPECT_EQ(vertexPositions(a, ia), vertexPositions(b, ib));
  // 15 x 15 cells of two triangles: every interior edge is one hinge.
  EXPECT_EQ(b.clothCounts(ib).constraints[static_cast<int>(ConstraintKind::Bend)], 3 * 15 * 15 - 2 * 15);
}

TEST(MeshCloth, CheckRefusesWhatHasNoMeaningNamingTheField) {
  const MeshClothDef good = gridMesh(3, 1.0f, 1.0f);
  EXPECT_STREQ(checkMeshClothDef(good), "");
  auto error = [&](auto change) {
    MeshClothDef def = good;
    change(def);
    return std::string(checkMeshClothDef(def));
  };
  EXPECT_NE(error([](MeshClothDef& d) { d.triangles[4] = 9; }).find("triangles"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.triangles.pop_back(); }).find("triangles"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.positions[2].y = NAN; }).find("positions"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.positions[2].y = 1e5f; }).find("positions"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.positions.clear(); }).find("positions"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.pinned.push_back(9); }).find("pinned"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.vertexMasses = {1.0f}; }).find("vertexMasses"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.vertexMasses.assign(9, -1.0f); }).find("vertexMasses"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.mass = 0.0f; }).find("mass"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.weldDistance = NAN; }).find("weldDistance"), std::string::npos);
  EXPECT_NE(error([](MeshClothDef& d) { d.bend.stiffness = 2.0f; }).find("stiffness"), std::string::npos);
  // Every triangle on a line: nothing is left to simulate.
  EXPECT_NE(error([](MeshClothDef& d) {
              for (Vec3& p : d.positions) p.y = 0.0f;
            }).find("none is left"),
            std::string::npos);
  // A hostile cluster: a million copies of one point in a few triangles, checked in bounded time.
  MeshClothDef cluster;
  cluster.positions.assign(1 << 20, Vec3{1.0f, 1.0f, 1.0f});
  for (std::uint32_t v = 0; v + 2 < cluster.positions.size(); v += 3)
    cluster.triangles.insert(cluster.triangles.end(), {v, v + 1, v + 2});
  EXPECT_NE(std::string(checkMeshClothDef(cluster)).find("none is left"), std::string::npos);
}

}  // namespace
}  // namespace drape
