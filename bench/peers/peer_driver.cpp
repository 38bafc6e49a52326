// drape_peers: drape, Bullet, NvCloth and Jolt on the same cloths in one process run, side by side
// (issue 11, "Peers side by side"). For each cloth -- the curtain of bench/curtain.h at several N, the
// irregular 50,311-vertex disc and the 256 x 256 grid from scripts/make_meshes.py --bench -- every
// engine builds it from the same particles, pins, masses and links (peer_cloth.h) and settles it for
// 60 steps (1 s, untimed); then the engines are timed over the same number of steps in 5 blocks
// taken in turns (block 1 of every engine, then block 2, ...), and each one's median is reported.
// Then the bounding box and the worst relative stretch of the cloth's edges are printed from the
// engine's final positions, after the same simulated time: no engine may be fast because it does
// less. Each engine's own way of solving (iterations or substeps, order, law) is noted under the
// table; bench/README.md and docs/performance.md say what differs.
//
// Usage: drape_peers [--sizes=30,64,128,255] [--no-meshes] [--engines=drape,bullet,nvcloth,jolt]
//                    [--jolt-compliance=C] [--jolt-own-constraints] [--no-tethers] [--csv FILE]
//   --sizes: the curtains' N (2 .. 2048); NvCloth takes at most 65,532 particles (N = 255).
//   --no-meshes: the curtains only.
//   --engines: a subset, in the order given; drape is drape on 1 thread, drape2 on 2 (the ratios
//     are against both), drape-sub drape on 1 thread with its 10 sweeps as 10 substeps of one sweep
//     (NvCloth's and Jolt's way).
//   --jolt-compliance: Jolt's edge compliance, m/N (default 0, rigid as the others).
//   --jolt-own-constraints: Jolt gets the edges of its own CreateConstraints (EBendType::None) from
//     the triangles instead of the cloth's links (on the grid: skip-one links too).
//   --no-tethers: drape and NvCloth without their tethers (Bullet and Jolt have none here).
//   --csv FILE: also one row per cloth and engine.
// Engines this build lacks (Bullet not installed, DRAPE_PEERS_DIR not set) are listed and skipped.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "curtain.h"
#include "drape/drape.h"
#include "peers/peer_cloth.h"
#include "peers/peer_engine.h"

namespace {

using peers::PeerCloth;
using peers::PeerEngine;

constexpr int kBlocks = 5;

struct Options {
  std::vector<int> sizes{30, 64, 128, 255};
  bool meshes = true;
  std::vector<std::string> engines{"drape", "drape2", "drape-sub", "bullet", "nvcloth", "jolt"};
  float joltCompliance = 0.0f;
  bool joltOwnConstraints = false;
  bool tethers = true;
  std::string csv;
};

// One engine's figures on one cloth.
struct Run {
  std::string engine;
  int threads = 1;
  int particles = 0;
  int constraints = 0;
  std::int64_t timedSteps = 0;
  double msPerStep = 0.0;  // median block
  float stretch = 0.0f;
  float over10 = 0.0f;  // fraction of the structural links stretched more than 10 %
  bool finite = true;   // every final position finite
  curtain::Box box;
  std::string note;
  double nsPerConstraintIteration() const { return 1e6 * msPerStep / (double{1} * constraints * peers::kIterations); }
};

// At least 60 timed steps (one simulated second), more for small cloths (about 2 million
// particle-steps), a multiple of kBlocks; the same for every engine on a cloth.
std::int64_t timedSteps(std::size_t particles) {
  const std::int64_t steps = std::max<std::int64_t>(60, 2'000'000 / static_cast<std::int64_t>(particles));
  return steps / kBlocks * kBlocks;
}

// Milliseconds per step of one block of `steps` steps.
double timeBlock(std::int64_t steps, PeerEngine& engine) {
  const double start = curtain::nowSeconds();
  for (std::int64_t k = 0; k < steps; ++k) engine.step();
  return 1e3 * (curtain::nowSeconds() - start) / static_cast<double>(steps);
}

// The engines of this build, by name, each a maker of a fresh engine. "drape" is drape on 1 thread,
// "drape2" on 2 threads.
std::map<std::string, std::function<std::unique_ptr<PeerEngine>()>> engineMakers(const Options& options) {
  std::map<std::string, std::function<std::unique_ptr<PeerEngine>()>> makers;
  makers["drape"] = [tethers = options.tethers] { return peers::makeDrapeEngine(1, tethers); };
  makers["drape2"] = [tethers = options.tethers] { return peers::makeDrapeEngine(2, tethers); };
  makers["drape-sub"] = [tethers = options.tethers] { return peers::makeDrapeEngine(1, tethers, true); };
#if defined(DRAPE_PEER_BULLET)
  makers["bullet"] = [] { return peers::makeBulletEngine(); };
#endif
#if defined(DRAPE_PEER_NVCLOTH)
  makers["nvcloth"] = [tethers = options.tethers] { return peers::makeNvClothEngine(tethers); };
#endif
#if defined(DRAPE_PEER_JOLT)
  makers["jolt"] = [compliance = options.joltCompliance, own = options.joltOwnConstraints] {
    return peers::makeJoltEngine(compliance, own);
  };
#endif
  (void)options;
  return makers;
}

// Every engine on one cloth: each built and settled, then timed in turns, block k of every engine
// before block k + 1 of any, so that a host busier in one minute than in the next slows every
// engine alike (the ratios are what the table is for); each engine's figure is the median of its
// kBlocks blocks, so that a block disturbed by the host does not move it.
std::vector<Run> runEngines(const std::vector<std::unique_ptr<PeerEngine>>& engines, const PeerCloth& cloth) {
  for (const std::unique_ptr<PeerEngine>& engine : engines) {
    engine->build(cloth);
    for (int settle = 0; settle < curtain::kSettleSteps; ++settle) engine->step();
  }
  const std::int64_t steps = timedSteps(cloth.positions.size());
  std::vector<std::array<double, kBlocks>> blockMs(engines.size());
  for (int block = 0; block < kBlocks; ++block)
    for (std::size_t e = 0; e < engines.size(); ++e) blockMs[e][block] = timeBlock(steps / kBlocks, *engines[e]);
  std::vector<Run> runs;
  for (std::size_t e = 0; e < engines.size(); ++e) {
    PeerEngine& engine = *engines[e];
    Run run;
    run.engine = engine.name();
    run.threads = engine.threads();
    run.particles = static_cast<int>(cloth.positions.size());
    run.constraints = engine.constraints();
    run.timedSteps = steps;
    std::sort(blockMs[e].begin(), blockMs[e].end());
    run.msPerStep = blockMs[e][kBlocks / 2];
    std::vector<drape::Vec3> positions;
    engine.positions(positions);
    for (const drape::Vec3& p : positions) {
      run.finite = run.finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      run.box.add(p.x, p.y, p.z);
    }
    run.stretch = peers::worstStretch(cloth, positions);
    run.over10 = peers::fractionStretchedOver(cloth, positions, 0.1f);
    run.note = engine.note();
    runs.push_back(run);
  }
  return runs;
}

std::string boxText(const curtain::Box& box) {
  char text[128];
  std::snprintf(text, sizeof text, "x %6.3f..%6.3f y %6.3f..%6.3f z %6.3f..%6.3f", box.min[0], box.max[0], box.min[1],
                box.max[1], box.min[2], box.max[2]);
  return text;
}

void printRun(const PeerCloth& cloth, const Run& run) {
  std::printf("%-14s %-9s %2d  %9d  %11d  %10.3f  %8.2f  %9.2e  %5.1f %%  %s\n", cloth.name.c_str(), run.engine.c_str(),
              run.threads, run.particles, run.constraints, run.msPerStep, run.nsPerConstraintIteration(),
              static_cast<double>(run.stretch), 100.0 * double{run.over10},
              run.finite ? boxText(run.box).c_str() : "(positions not finite: the cloth blew up)");
}

void writeCsvRow(std::ofstream& csv, const PeerCloth& cloth, const Run& run) {
  csv << cloth.name << ',' << run.engine << ',' << run.threads << ',' << run.particles << ',' << run.constraints << ','
      << peers::kIterations << ',' << curtain::kSettleSteps << ',' << run.timedSteps << ',' << run.msPerStep << ','
      << run.nsPerConstraintIteration() << ',' << run.stretch << ',' << run.over10 << ',' << (run.finite ? 1 : 0);
  for (int axis = 0; axis < 3; ++axis) csv << ',' << run.box.min[axis] << ',' << run.box.max[axis];
  csv << ",\"" << run.note << "\"\n";
}

[[noreturn]] void usage(std::string_view bad) {
  std::fprintf(stderr,
               "drape_peers: bad argument '%.*s'\nusage: drape_peers [--sizes=30,64,...] [--no-meshes] "
               "[--engines=drape,drape2,drape-sub,bullet,nvcloth,jolt] [--jolt-compliance=C] [--jolt-own-constraints] "
               "[--no-tethers] [--csv FILE]\n",
               static_cast<int>(bad.size()), bad.data());
  std::exit(2);
}

std::vector<std::string> splitList(std::string_view list) {
  std::vector<std::string> items;
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    items.emplace_back(list.substr(0, comma));
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
  }
  return items;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k];
    if (arg.rfind("--sizes=", 0) == 0) {
      options.sizes.clear();
      for (const std::string& item : splitList(arg.substr(8))) {
        char* end = nullptr;
        const long value = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || value < 2 || value > 2048) usage(item);
        options.sizes.push_back(static_cast<int>(value));
      }
    } else if (arg == "--no-meshes") {
      options.meshes = false;
    } else if (arg.rfind("--engines=", 0) == 0) {
      options.engines = splitList(arg.substr(10));
      if (options.engines.empty()) usage(arg);
    } else if (arg.rfind("--jolt-compliance=", 0) == 0) {
      const std::string value(arg.substr(18));
      char* end = nullptr;
      options.joltCompliance = std::strtof(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(options.joltCompliance >= 0.0f)) usage(arg);
    } else if (arg == "--jolt-own-constraints") {
      options.joltOwnConstraints = true;
    } else if (arg == "--no-tethers") {
      options.tethers = false;
    } else if (arg == "--csv" && k + 1 < argc) {
      options.csv = argv[++k];
    } else if (arg.rfind("--csv=", 0) == 0 && arg.size() > 6) {
      options.csv = std::string(arg.substr(6));
    } else {
      usage(arg);
    }
  }
  return options;
}

std::vector<PeerCloth> clothsOf(const Options& options) {
  std::vector<PeerCloth> cloths;
  for (const int n : options.sizes) cloths.push_back(peers::curtainCloth(n));
#if defined(DRAPE_BENCH_MESH_DIR)
  if (options.meshes) {
    const std::string dir = DRAPE_BENCH_MESH_DIR;
    if (auto disc = peers::meshCloth("disc_50k", dir + "/disc_50k.obj", "rim")) cloths.push_back(std::move(*disc));
    if (auto grid = peers::meshCloth("grid_256", dir + "/grid_256.obj", "top-corners"))
      cloths.push_back(std::move(*grid));
  }
#else
  if (options.meshes) std::printf("(no bench meshes in this build: Python 3 or drape_mesh missing)\n");
#endif
  return cloths;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  const auto makers = engineMakers(options);
  std::vector<std::string> engines;
  for (const std::string& name : options.engines) {
    if (makers.count(name) != 0) {
      engines.push_back(name);
    } else if (name == "drape" || name == "drape2" || name == "drape-sub" || name == "bullet" || name == "nvcloth" ||
               name == "jolt") {
      std::printf(
          "(%s is not in this build: %s)\n", name.c_str(),
          name == "bullet" ? "Bullet was not found" : "configure with -DDRAPE_PEERS_DIR=... (the peers preset)");
    } else {
      usage(name);
    }
  }
  std::ofstream csv;
  if (!options.csv.empty()) {
    csv.open(options.csv);
    if (!csv) {
      std::fprintf(stderr, "drape_peers: cannot write %s\n", options.csv.c_str());
      return 2;
    }
    csv << "cloth,engine,threads,particles,constraints,iterations,settle_steps,timed_steps,ms_per_step,"
           "ns_per_constraint_iteration,worst_stretch,fraction_over_10_percent,finite,box_min_x,box_max_x,box_min_y,"
           "box_max_y,box_min_z,box_max_z,"
           "note\n";
  }
  std::printf(
      "drape_peers: %d iterations per 1/60 s step, gravity %.2f, 1 kg cloths, rigid links, drape and NvCloth tethers "
      "%s, "
      "drape simd %s\n",
      peers::kIterations, double{peers::kGravity}, options.tethers ? "on" : "off",
      drape::simdLevelName(drape::simdLevel()));
  std::printf("settle %d steps, then time T steps in %d blocks (median); box and stretch after %d + T steps\n\n",
              curtain::kSettleSteps, kBlocks, curtain::kSettleSteps);
  std::printf("%-14s %-9s %2s  %9s  %11s  %10s  %8s  %9s  %7s  %s\n", "cloth", "engine", "th", "particles",
              "constraints", "ms/step", "ns/c-it", "stretch", ">10%", "bounding box after the run (m)");
  std::map<std::string, std::string> notes;
  for (const PeerCloth& cloth : clothsOf(options)) {
    std::vector<std::unique_ptr<PeerEngine>> present;
    for (const std::string& name : engines) {
      std::unique_ptr<PeerEngine> engine = makers.at(name)();
      const std::string reason = engine->cannotSimulate(cloth);
      if (!reason.empty()) {
        std::printf("%-14s %-9s skipped: %s\n", cloth.name.c_str(), engine->name().c_str(), reason.c_str());
        continue;
      }
      present.push_back(std::move(engine));
    }
    const std::vector<Run> runs = runEngines(present, cloth);
    for (const Run& run : runs) {
      printRun(cloth, run);
      if (csv) writeCsvRow(csv, cloth, run);
      notes[run.engine] = run.note;
    }
    std::fflush(stdout);
    // How many times longer each peer's step is than drape's on 1 thread (and 2, where it ran).
    const Run* one = nullptr;
    const Run* two = nullptr;
    for (const Run& run : runs) {
      if (run.engine == "drape" && run.threads == 1) one = &run;
      if (run.engine == "drape" && run.threads > 1) two = &run;
    }
    if (one != nullptr) {
      std::printf("%-14s peer/drape:", "");
      for (const Run& run : runs) {
        if (run.engine == "drape") continue;
        std::printf("  %s %.2fx", run.engine.c_str(), run.msPerStep / one->msPerStep);
        if (two != nullptr) std::printf(" (%.2fx 2 threads)", run.msPerStep / two->msPerStep);
      }
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  std::printf("\n");
  for (const auto& [engine, note] : notes) std::printf("%-9s %s\n", engine.c_str(), note.c_str());
  return 0;
}
