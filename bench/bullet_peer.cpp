// drape_bullet_peer: drape and Bullet's btSoftBody on the same curtain (curtain.h), in the same
// process run, side by side (issue 4, "Performance: measured side by side against Bullet").
//
// For every N (default 30, 64, 128, 256, 512) it builds the N x N curtain three times: drape on 1
// thread, drape on 2 threads, Bullet (single-threaded: btSoftRigidDynamicsWorld has no threaded soft
// body solver), each one settled for 60 steps (1 s, untimed) and then timed over the same number of
// steps in 5 blocks, of which the median is reported. Because every engine simulates the same time,
// the cloth's bounding box and the largest relative stretch of its structural links at the end are
// printed for each: neither side may be fast because it does less.
//
// Same curtain on both sides: same particles and positions (Bullet's patch nodes are indexed like
// drape's particles, j*N + i), same two pinned corners, same links (structural + both diagonals of
// every cell; Bullet's CreatePatch makes only one diagonal per cell, alternating, so the other one is
// appended), rigid links (drape compliance 0 and stiffness 1, Bullet material kLST = 1), same mass
// per particle, gravity -9.81, dt = 1/60 in one step of one substep, 10 position sweeps, no damping,
// drag, lift, pressure, volume or pose matching, no collisions. Both integrate the same way
// (Bullet's v += g dt, x += v dt, then v = (x - x_old) / dt after the sweeps is drape's Verlet step).
// What still differs, on purpose, is each engine's own design: drape solves links in colour batches
// with vector kernels and adds tethers (--no-tethers removes them); Bullet solves links in creation
// order with its square-root-free approximation (--sqrt-approx gives drape the same approximation,
// SolverSettings::sqrtApproximation) and updates a bounding-volume tree of its nodes every step.
//
// Usage: drape_bullet_peer [--sizes=30,64,...] [--bending[=bullet|skip-one]] [--no-tethers]
//                          [--sqrt-approx] [--csv FILE]
//   --bending, --bending=bullet: Bullet's generateBendingConstraints(2) against drape's bend links.
//     Bullet's links then join every pair of nodes two links apart (16 neighbours per node against
//     drape's 4), and it builds an N^2 x N^2 distance table, so it runs only for N <= 128.
//   --bending=skip-one: Bullet gets drape's bend links exactly ((i,j)-(i+2,j) and (i,j)-(i,j+2)).
//   --seed-cloth: the cloth of the hanging seed scene instead of the curtain: pinned along its whole
//     top row, 4 substeps of 2 sweeps per 1/60 s step, bend links (drape's, given to Bullet as with
//     --bending=skip-one unless --bending says otherwise); default size 30. Bullet takes 4 steps of
//     1/240 s with 2 position sweeps each. Projectiles, the ground and damping are left out on both
//     sides (Bullet's soft bodies meet rigid spheres through another solver altogether).
//   --csv FILE: also writes one row per engine and N.
// Bullet is skipped for a size at which its step is predicted (from the previous size, by the
// number of particles) to take more than a second; the N = 512 step takes about 0.6 s.

#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "curtain.h"
#include "drape/drape.h"

namespace {

enum class Bending { None, Bullet, SkipOne };

struct Options {
  std::vector<int> sizes{30, 64, 128, 256, 512};
  Bending bending = Bending::None;
  bool seedCloth = false;                 // the hanging seed scene's cloth settings instead of the curtain's
  int substeps = 1;                       // per 1/60 s step
  int iterations = curtain::kIterations;  // sweeps per substep
  int sweeps() const { return substeps * iterations; }
  bool tethers = true;      // drape's default: tethers on
  bool sqrtApprox = false;  // drape's default: exact lengths
  std::string csv;          // empty: no CSV
};

// What one engine did on one curtain.
struct Run {
  std::string engine;  // "drape" or "bullet"
  int threads = 1;
  int particles = 0;
  int links = 0;  // distance constraints (drape's tethers not counted)
  std::int64_t timedSteps = 0;
  double msPerStep = 0.0;                 // median of the timed blocks
  double bytesPerParticle = -1.0;         // heap bytes the cloth added (mallinfo2), the same way for both
  double libraryBytesPerParticle = -1.0;  // drape's own count (ClothCounts::bytes); -1 for Bullet
  curtain::Box box;
  float maxStretch = 0.0f;
};

constexpr int kBlocks = 5;
constexpr int kLargestBulletBendingN = 128;  // generateBendingConstraints allocates N^4 ints
constexpr double kBulletStepLimitMs = 1000.0;

// At least 60 timed steps (one simulated second), more for small N, a multiple of kBlocks.
std::int64_t timedSteps(int n) {
  const std::int64_t steps = std::max<std::int64_t>(60, 2'000'000 / (std::int64_t{n} * n));
  return steps / kBlocks * kBlocks;
}

// Times steps in kBlocks equal blocks and returns the median block's milliseconds per step: a block
// disturbed by another process on the host does not move the median.
template <typename Step>
double timeSteps(std::int64_t steps, Step step) {
  std::array<double, kBlocks> blockMs{};
  const std::int64_t perBlock = steps / kBlocks;
  for (double& ms : blockMs) {
    const double start = curtain::nowSeconds();
    for (std::int64_t k = 0; k < perBlock; ++k) step();
    ms = 1e3 * (curtain::nowSeconds() - start) / static_cast<double>(perBlock);
  }
  std::sort(blockMs.begin(), blockMs.end());
  return blockMs[kBlocks / 2];
}

float restSpacing(int n) { return curtain::kSize / static_cast<float>(n - 1); }

Run runDrape(int n, int threads, const Options& options) {
  drape::WorldDef def = curtain::worldDef(threads);
  def.solver.sqrtApproximation = options.sqrtApprox;
  def.solver.substeps = options.substeps;
  def.solver.iterations = options.iterations;
  drape::World world(def);
  drape::ClothDef clothDef = curtain::clothDef(n, options.bending != Bending::None);
  clothDef.tethers = options.tethers;
  if (options.seedCloth) clothDef.pinned = drape::pinnedParticles(drape::PinPattern::FirstRow, n, n);

  const std::int64_t heapBefore = curtain::heapBytesInUse();
  const drape::ClothId id = world.addCloth(clothDef);
  world.step();  // the first settling step, so that any buffer made on first use is counted
  const std::int64_t heapAfter = curtain::heapBytesInUse();
  for (int step = 1; step < curtain::kSettleSteps; ++step) world.step();

  Run run;
  run.engine = "drape";
  run.threads = world.threadCount();
  run.timedSteps = timedSteps(n);
  run.msPerStep = timeSteps(run.timedSteps, [&] { world.step(); });
  const drape::ClothCounts counts = world.clothCounts(id);
  run.particles = counts.particles;
  run.links = curtain::constraintCount(counts);
  run.libraryBytesPerParticle = static_cast<double>(counts.bytes) / run.particles;
  if (heapBefore >= 0) run.bytesPerParticle = static_cast<double>(heapAfter - heapBefore) / run.particles;
  const drape::ClothView view = world.cloth(id);
  for (int k = 0; k < run.particles; ++k) run.box.add(view.x[k], view.y[k], view.z[k]);
  run.maxStretch = curtain::maxStructuralStretch(n, restSpacing(n), [&](int k) {
    return std::array<float, 3>{view.x[k], view.y[k], view.z[k]};
  });
  return run;
}

// A Bullet soft-rigid world with nothing but the soft body: the members are built in this order.
struct BulletWorld {
  btSoftBodyRigidBodyCollisionConfiguration collision;
  btCollisionDispatcher dispatcher{&collision};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btSoftRigidDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision};
};

// The second diagonal of every cell: CreatePatch(gendiags = true) links (i,j)-(i+1,j+1) in cells
// with i + j odd and (i+1,j)-(i,j+1) in the others; drape links both in every cell.
void appendOtherDiagonals(btSoftBody& body, int n) {
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int k = j * n + i;
      if ((i + j) & 1) {
        body.appendLink(k + 1, k + n);
      } else {
        body.appendLink(k, k + n + 1);
      }
    }
  }
}

// drape's bend family: (i,j)-(i+2,j) and (i,j)-(i,j+2).
void appendSkipOneLinks(btSoftBody& body, int n) {
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      if (i + 2 < n) body.appendLink(k, k + 2);
      if (j + 2 < n) body.appendLink(k, k + 2 * n);
    }
  }
}

// Bullet's configuration for the curtain. Defaults that already match are set anyway, so that the
// comparison does not depend on a Bullet version's defaults.
void configureBullet(btSoftBody& body, const Options& options) {
  btSoftBody::Config& cfg = body.m_cfg;
  cfg.piterations = options.iterations;  // position sweeps over the links per substep, as drape's
  cfg.viterations = 0;                   // no velocity sweeps: drape has none
  cfg.diterations = 0;                   // no drift correction: drape has none
  cfg.citerations = 0;                   // no clusters
  cfg.kDP = 0;                           // no damping (drape's damping is 0)
  cfg.kDG = 0;                           // no drag ...
  cfg.kLF = 0;                           // ... nor lift: drape has no wind here
  cfg.kPR = 0;                           // no pressure ...
  cfg.kVC = 0;                           // ... nor volume conservation: a cloth is open
  cfg.kMT = 0;                           // no pose matching
  cfg.timescale = 1;
  cfg.collisions = 0;  // nothing to collide with (drape's curtain has no ground either)
  btSoftBody::Material& material = *body.m_materials[0];
  material.m_kLST = 1;  // rigid links, as drape's stiffness 1, compliance 0
  material.m_kAST = 1;
  material.m_kVST = 1;
  body.setActivationState(DISABLE_DEACTIVATION);  // never put to sleep while timed
}

// Links per kind, from the index difference of their ends (both engines index j*n + i).
struct LinkKinds {
  int structural = 0, diagonal = 0, skipOne = 0, other = 0;
};

LinkKinds classifyLinks(const btSoftBody& body, int n) {
  LinkKinds kinds;
  for (int l = 0; l < body.m_links.size(); ++l) {
    const btSoftBody::Link& link = body.m_links[l];
    const int a = static_cast<int>(link.m_n[0] - &body.m_nodes[0]);
    const int b = static_cast<int>(link.m_n[1] - &body.m_nodes[0]);
    const int d = std::abs(a - b), ia = a % n, ib = b % n, di = std::abs(ia - ib);
    if ((d == 1 && di == 1) || (d == n && di == 0)) {
      ++kinds.structural;
    } else if ((d == n + 1 && di == 1) || (d == n - 1 && di == 1)) {
      ++kinds.diagonal;
    } else if ((d == 2 && di == 2) || (d == 2 * n && di == 0)) {
      ++kinds.skipOne;
    } else {
      ++kinds.other;
    }
  }
  return kinds;
}

std::optional<Run> runBullet(int n, const Options& options, LinkKinds& kinds) {
  if (options.bending == Bending::Bullet && n > kLargestBulletBendingN) return std::nullopt;
  BulletWorld bullet;
  btSoftBodyWorldInfo& info = bullet.world.getWorldInfo();
  info.m_gravity = btVector3(0, curtain::kGravity, 0);
  info.air_density = 0;
  info.water_density = 0;
  info.m_sparsesdf.Initialize();
  bullet.world.setGravity(btVector3(0, curtain::kGravity, 0));

  const std::int64_t heapBefore = curtain::heapBytesInUse();
  const float left = -0.5f * curtain::kSize, right = 0.5f * curtain::kSize;
  const float top = curtain::kTop, bottom = curtain::kTop - curtain::kSize;
  // Corners 00, 10, 01, 11 with x along i and y along j as drape's axes; fixeds 1 + 2 pins nodes
  // (0, 0) and (N-1, 0), drape's PinPattern::FirstRowEnds.
  btSoftBody* body =
      btSoftBodyHelpers::CreatePatch(info, btVector3(left, top, 0), btVector3(right, top, 0),
                                     btVector3(left, bottom, 0), btVector3(right, bottom, 0), n, n, 1 + 2, true);
  appendOtherDiagonals(*body, n);
  if (options.bending == Bending::SkipOne) appendSkipOneLinks(*body, n);
  if (options.bending == Bending::Bullet) body->generateBendingConstraints(2, body->m_materials[0]);
  configureBullet(*body, options);
  // drape shares its mass between all N * N particles and gives the pinned ones infinite mass.
  const btScalar particleMass = curtain::kMass / static_cast<btScalar>(n * n);
  for (int k = 0; k < body->m_nodes.size(); ++k) {
    const bool pinned = body->m_nodes[k].m_im == 0 || (options.seedCloth && k < n);  // the seed cloth: row 0
    body->setMass(k, pinned ? 0 : particleMass);
  }
  bullet.world.addSoftBody(body);
  // maxSubSteps = 0: one internal step of exactly the given time (no fixed-step accumulator, no
  // interpolation); drape's substeps are that many such steps.
  const btScalar substep = curtain::kTimestep / static_cast<btScalar>(options.substeps);
  auto step = [&] {
    for (int k = 0; k < options.substeps; ++k) bullet.world.stepSimulation(substep, 0);
  };
  step();  // first settling step, as for drape
  const std::int64_t heapAfter = curtain::heapBytesInUse();
  for (int settle = 1; settle < curtain::kSettleSteps; ++settle) step();

  Run run;
  run.engine = "bullet";
  run.threads = 1;
  run.timedSteps = timedSteps(n);
  run.msPerStep = timeSteps(run.timedSteps, step);
  run.particles = body->m_nodes.size();
  run.links = body->m_links.size();
  if (heapBefore >= 0) run.bytesPerParticle = static_cast<double>(heapAfter - heapBefore) / run.particles;
  for (int k = 0; k < run.particles; ++k) {
    const btVector3& x = body->m_nodes[k].m_x;
    run.box.add(x.x(), x.y(), x.z());
  }
  run.maxStretch = curtain::maxStructuralStretch(n, restSpacing(n), [&](int k) {
    const btVector3& x = body->m_nodes[k].m_x;
    return std::array<float, 3>{x.x(), x.y(), x.z()};
  });
  kinds = classifyLinks(*body, n);
  bullet.world.removeSoftBody(body);
  delete body;
  return run;
}

double simulatedSeconds(const Run& run) {
  return static_cast<double>(curtain::kSettleSteps + run.timedSteps) * double{curtain::kTimestep};
}

// True when two runs ended in the same state, to the bit (drape promises it for every thread count).
bool sameResult(const Run& a, const Run& b) {
  for (int axis = 0; axis < 3; ++axis) {
    if (a.box.min[axis] != b.box.min[axis] || a.box.max[axis] != b.box.max[axis]) return false;
  }
  return a.maxStretch == b.maxStretch;
}

double nsPerLinkIteration(const Run& run, const Options& options) {
  return 1e6 * run.msPerStep / (run.links * options.sweeps());
}

std::string boxText(const curtain::Box& box) {
  char text[128];
  std::snprintf(text, sizeof text, "x %.3f..%.3f y %.3f..%.3f z %.3f..%.3f", box.min[0], box.max[0], box.min[1],
                box.max[1], box.min[2], box.max[2]);
  return text;
}

const char* bendingName(Bending bending) {
  return bending == Bending::None ? "none" : bending == Bending::Bullet ? "bullet" : "skip-one";
}

void writeCsvHeader(std::ofstream& csv) {
  csv << "n,engine,threads,particles,links,iterations,bending,tethers,sqrt_approx,settle_steps,timed_steps,"
         "simulated_s,ms_per_step,steps_per_s,ns_per_link_iteration,bytes_per_particle,library_bytes_per_particle,box_"
         "min_x,box_max_x,"
         "box_min_y,box_max_y,box_min_z,box_max_z,max_structural_stretch\n";
}

void writeCsvRow(std::ofstream& csv, int n, const Run& run, const Options& options) {
  const double simulated = simulatedSeconds(run);
  csv << n << ',' << run.engine << ',' << run.threads << ',' << run.particles << ',' << run.links << ','
      << options.sweeps() << ',' << bendingName(options.bending) << ',' << (run.engine == "drape" && options.tethers)
      << ',' << (run.engine == "drape" && options.sqrtApprox) << ',' << curtain::kSettleSteps << ',' << run.timedSteps
      << ',' << simulated << ',' << run.msPerStep << ',' << 1e3 / run.msPerStep << ','
      << nsPerLinkIteration(run, options) << ',' << run.bytesPerParticle << ',' << run.libraryBytesPerParticle;
  for (int axis = 0; axis < 3; ++axis) csv << ',' << run.box.min[axis] << ',' << run.box.max[axis];
  csv << ',' << run.maxStretch << '\n';
}

void printRun(int n, const Run& run, const Options& options) {
  std::printf("%5d  %-6s %2d  %9d  %9d  %10.3f  %8.2f  %7.0f  %-48s %9.2e\n", n, run.engine.c_str(), run.threads,
              run.particles, run.links, run.msPerStep, nsPerLinkIteration(run, options), run.bytesPerParticle,
              boxText(run.box).c_str(), static_cast<double>(run.maxStretch));
}

// Exits with status 2 and a message for an argument it does not understand.
[[noreturn]] void usage(std::string_view bad) {
  std::fprintf(stderr,
               "drape_bullet_peer: bad argument '%.*s'\nusage: drape_bullet_peer [--sizes=30,64,...] "
               "[--bending[=bullet|skip-one]] [--no-tethers] [--sqrt-approx] [--seed-cloth] [--csv FILE]\n",
               static_cast<int>(bad.size()), bad.data());
  std::exit(2);
}

std::vector<int> parseSizes(std::string_view list) {
  std::vector<int> sizes;
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    const std::string item(list.substr(0, comma));
    char* end = nullptr;
    const long value = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || value < 2 || value > 2048) usage(item);
    sizes.push_back(static_cast<int>(value));
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
  }
  if (sizes.empty()) usage("--sizes=");
  return sizes;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  bool sizesGiven = false, bendingGiven = false;
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k];
    if (arg.rfind("--bending", 0) == 0) bendingGiven = true;
    if (arg.rfind("--sizes=", 0) == 0) {
      options.sizes = parseSizes(arg.substr(8));
      sizesGiven = true;
    } else if (arg == "--seed-cloth") {
      options.seedCloth = true;
    } else if (arg == "--bending" || arg == "--bending=bullet") {
      options.bending = Bending::Bullet;
    } else if (arg == "--bending=skip-one") {
      options.bending = Bending::SkipOne;
    } else if (arg == "--no-tethers") {
      options.tethers = false;
    } else if (arg == "--sqrt-approx") {
      options.sqrtApprox = true;
    } else if (arg == "--csv" && k + 1 < argc) {
      options.csv = argv[++k];
    } else if (arg.rfind("--csv=", 0) == 0 && arg.size() > 6) {
      options.csv = std::string(arg.substr(6));
    } else {
      usage(arg);
    }
  }
  if (options.seedCloth) {
    options.substeps = 4;
    options.iterations = 2;
    if (!bendingGiven) options.bending = Bending::SkipOne;
    if (!sizesGiven) options.sizes = {30};
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  std::ofstream csv;
  if (!options.csv.empty()) {
    csv.open(options.csv);
    if (!csv) {
      std::fprintf(stderr, "drape_bullet_peer: cannot write %s\n", options.csv.c_str());
      return 2;
    }
    writeCsvHeader(csv);
  }
  std::printf(
      "%s: N x N, %.0f m x %.0f m, pinned %s, %d sweeps per substep, dt = 1/60, %d substeps, "
      "bending %s, drape tethers %s, drape %s lengths, simd %s\n",
      options.seedCloth ? "seed cloth" : "curtain", double{curtain::kSize}, double{curtain::kSize},
      options.seedCloth ? "along the top row" : "at the two top corners", options.iterations, options.substeps,
      bendingName(options.bending), options.tethers ? "on" : "off",
      options.sqrtApprox ? "approximate (as Bullet)" : "exact", drape::simdLevelName(drape::simdLevel()));
  std::printf("settle %d steps, then time T steps in %d blocks (median); box and stretch after %d + T steps\n\n",
              curtain::kSettleSteps, kBlocks, curtain::kSettleSteps);
  std::printf("%5s  %-6s %2s  %9s  %9s  %10s  %8s  %7s  %-48s %9s\n", "N", "engine", "th", "particles", "links",
              "ms/step", "ns/link", "B/part", "bounding box after the run (m)", "stretch");

  double previousBulletMs = 0.0;
  int previousBulletN = 0;
  for (const int n : options.sizes) {
    const Run one = runDrape(n, 1, options);
    const Run two = runDrape(n, 2, options);
    printRun(n, one, options);
    printRun(n, two, options);
    if (csv) writeCsvRow(csv, n, one, options);
    if (csv) writeCsvRow(csv, n, two, options);
    // Bullet's step grows with the number of particles (links and nodes per particle are fixed).
    const double scale = previousBulletN > 0 ? static_cast<double>(n) / previousBulletN : 0.0;
    const double predictedMs = previousBulletMs * scale * scale;
    LinkKinds kinds;
    const std::optional<Run> bullet = predictedMs > kBulletStepLimitMs ? std::nullopt : runBullet(n, options, kinds);
    if (!bullet) {
      std::printf("%5d  bullet skipped (%s)\n", n,
                  predictedMs > kBulletStepLimitMs ? "predicted > 1 s per step" : "N^2 x N^2 bending table");
    } else {
      printRun(n, *bullet, options);
      if (csv) writeCsvRow(csv, n, *bullet, options);
      std::printf(
          "%5s  bullet/drape: %.2fx (1 thread), %.2fx (2 threads); bullet links: %d structural, %d "
          "diagonal, %d skip-one, %d other; drape 1 and 2 threads %s; simulated %.2f s\n",
          "", bullet->msPerStep / one.msPerStep, bullet->msPerStep / two.msPerStep, kinds.structural, kinds.diagonal,
          kinds.skipOne, kinds.other, sameResult(one, two) ? "agree to the bit" : "DIFFER", simulatedSeconds(*bullet));
      previousBulletMs = bullet->msPerStep;
      previousBulletN = n;
    }
    std::fflush(stdout);
  }
  return 0;
}
