// NvCloth 1.1.6's CPU solver in drape_peers, through its public API only (Factory, Fabric, Cloth,
// Solver). The fabric is made with Factory::createFabric from the cloth's own links rather than by
// the mesh cooker (extensions/ClothFabricCooker), because the cooker adds a link between every pair
// of vertices two edges apart (its bending phases), and we want every engine to solve the same
// links. Like the cooker, it splits the links into sets that share no particle (NvCloth solves a
// set four links at a time) and makes each set a phase; every phase is rigid (stiffness 1, no
// stretch or compression limit). With tethers (drape_peers' default, as drape's), NvCloth's own
// tether constraints to the nearest pin of each group (PeerCloth::tethers), stiffness 1. No
// collision shapes, no wind, drag or lift, no damping.
//
// NvCloth's "iterations" are substeps: at solver frequency 600 Hz a 1/60 s step is 10 iterations,
// each integrating over 1/600 s and then sweeping every phase once. Its indices are 16-bit, so a
// cloth holds at most 65,532 particles (N = 255 is the largest square curtain). The CPU solver gives
// one work chunk per cloth: a cloth never spans threads, so one thread is what it uses.

#include <NvCloth/Callbacks.h>
#include <NvCloth/Cloth.h>
#include <NvCloth/Fabric.h>
#include <NvCloth/Factory.h>
#include <NvCloth/PhaseConfig.h>
#include <NvCloth/Solver.h>
#include <foundation/PxAllocatorCallback.h>
#include <foundation/PxErrorCallback.h>

#include <cstdio>
#include <cstdlib>

#include "peers/peer_engine.h"

namespace peers {

namespace {

/// Most particles of an NvCloth cloth: its indices are 16-bit (and its SIMD loads pad the arrays).
constexpr std::size_t kMostNvClothParticles = 65532;

// NvCloth wants 16-byte aligned memory from its allocator.
class AlignedAllocator final : public physx::PxAllocatorCallback {
 public:
  void* allocate(size_t size, const char*, const char*, int) override {
    return std::aligned_alloc(16, (size + 15) / 16 * 16);
  }
  void deallocate(void* ptr) override { std::free(ptr); }
};

class PrintingErrors final : public physx::PxErrorCallback {
 public:
  void reportError(physx::PxErrorCode::Enum code, const char* message, const char* file, int line) override {
    std::fprintf(stderr, "NvCloth error %d: %s (%s:%d)\n", static_cast<int>(code), message, file, line);
  }
};

class FailingAsserts final : public nv::cloth::PxAssertHandler {
 public:
  void operator()(const char* expression, const char* file, int line, bool&) override {
    std::fprintf(stderr, "NvCloth assert: %s (%s:%d)\n", expression, file, line);
    std::abort();
  }
};

// NvCloth's callbacks are process-wide: set once, for every engine made after.
void initializeNvCloth() {
  static AlignedAllocator allocator;
  static PrintingErrors errors;
  static FailingAsserts asserts;
  static const bool initialized = [] {
    nv::cloth::InitializeNvCloth(&allocator, &errors, &asserts, nullptr);
    return true;
  }();
  (void)initialized;
}

// The links split into sets that share no particle: each link in the first set free at both ends,
// in the cloth's order (sorted by vertex, so each set is walked in memory order).
struct LinkSets {
  std::vector<std::uint32_t> setEnds;  // inclusive prefix sum of links per set
  std::vector<float> rest;             // per link, in set order
  std::vector<std::uint32_t> indices;  // two per link, in set order
};

LinkSets colourLinks(const std::vector<Link>& links, std::size_t particles) {
  std::vector<std::uint64_t> taken(particles, 0);  // bit c: a link of set c touches the particle
  std::vector<int> colour(links.size());
  int colours = 0;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::uint64_t busy = taken[links[k].a] | taken[links[k].b];
    int c = 0;
    while (c < 64 && ((busy >> c) & 1u)) ++c;
    if (c == 64) {
      std::fprintf(stderr, "drape_peers: a particle with more than 64 links; NvCloth's sets are not made for it\n");
      std::exit(1);
    }
    colour[k] = c;
    taken[links[k].a] |= std::uint64_t{1} << c;
    taken[links[k].b] |= std::uint64_t{1} << c;
    colours = std::max(colours, c + 1);
  }
  LinkSets sets;
  std::uint32_t total = 0;
  for (int c = 0; c < colours; ++c) {
    for (std::size_t k = 0; k < links.size(); ++k) {
      if (colour[k] != c) continue;
      sets.rest.push_back(links[k].rest);
      sets.indices.push_back(links[k].a);
      sets.indices.push_back(links[k].b);
      ++total;
    }
    sets.setEnds.push_back(total);
  }
  return sets;
}

template <typename T>
nv::cloth::Range<const T> rangeOf(const std::vector<T>& values) {
  return nv::cloth::Range<const T>(values.data(), values.data() + values.size());
}

class NvClothEngine final : public PeerEngine {
 public:
  explicit NvClothEngine(bool tethers) : tethers_(tethers) {
    initializeNvCloth();
    factory_ = NvClothCreateFactoryCPU();
  }
  ~NvClothEngine() override {
    if (cloth_ != nullptr) {
      solver_->removeCloth(cloth_);
      NV_CLOTH_DELETE(cloth_);
    }
    if (fabric_ != nullptr) fabric_->decRefCount();
    if (solver_ != nullptr) NV_CLOTH_DELETE(solver_);
    NvClothDestroyFactory(factory_);
  }
  NvClothEngine(const NvClothEngine&) = delete;
  NvClothEngine& operator=(const NvClothEngine&) = delete;

  std::string name() const override { return "nvcloth"; }
  int threads() const override { return 1; }

  std::string cannotSimulate(const PeerCloth& cloth) const override {
    if (cloth.positions.size() <= kMostNvClothParticles) return {};
    return std::to_string(cloth.positions.size()) + " particles: NvCloth's 16-bit indices hold at most 65,532";
  }

  void build(const PeerCloth& cloth) override {
    const std::vector<Link> links = cloth.links();
    const LinkSets sets = colourLinks(links, cloth.positions.size());
    std::vector<std::uint32_t> phases(sets.setEnds.size());
    for (std::uint32_t p = 0; p < phases.size(); ++p) phases[p] = p;  // one phase per set
    const auto particles = static_cast<std::uint32_t>(cloth.positions.size());
    std::vector<std::uint32_t> anchors;
    std::vector<float> tetherLengths;
    if (tethers_) cloth.tethers(anchors, tetherLengths);
    fabric_ = factory_->createFabric(particles, rangeOf(phases), rangeOf(sets.setEnds), rangeOf(sets.rest),
                                     nv::cloth::Range<const float>(), rangeOf(sets.indices), rangeOf(anchors),
                                     rangeOf(tetherLengths), rangeOf(cloth.triangles));
    std::vector<physx::PxVec4> start;
    const std::vector<bool> pinned = cloth.pinMask();
    for (std::size_t v = 0; v < cloth.positions.size(); ++v) {
      const drape::Vec3 p = cloth.positions[v];
      start.emplace_back(p.x, p.y, p.z, pinned[v] ? 0.0f : 1.0f / cloth.masses[v]);  // w: inverse mass
    }
    cloth_ = factory_->createCloth(rangeOf(start), *fabric_);
    std::vector<nv::cloth::PhaseConfig> configs;
    for (std::uint32_t p = 0; p < phases.size(); ++p) {
      nv::cloth::PhaseConfig config(static_cast<std::uint16_t>(p));
      config.mStiffness = 1.0f;  // rigid: the whole violation per iteration
      config.mStiffnessMultiplier = 1.0f;
      config.mCompressionLimit = 1.0f;
      config.mStretchLimit = 1.0f;
      configs.push_back(config);
    }
    cloth_->setPhaseConfig(rangeOf(configs));
    cloth_->setSolverFrequency(static_cast<float>(kIterations) / kTimestep);  // 600 Hz: 10 iterations a step
    cloth_->setGravity(physx::PxVec3(0.0f, kGravity, 0.0f));
    cloth_->setDamping(physx::PxVec3(0.0f, 0.0f, 0.0f));
    cloth_->setLinearDrag(physx::PxVec3(0.0f, 0.0f, 0.0f));
    cloth_->setAngularDrag(physx::PxVec3(0.0f, 0.0f, 0.0f));
    cloth_->setDragCoefficient(0.0f);
    cloth_->setLiftCoefficient(0.0f);
    // Tethers as drape's (unilateral: a particle is only pulled back within its length).
    cloth_->setTetherConstraintStiffness(tethers_ ? 1.0f : 0.0f);
    cloth_->setTetherConstraintScale(1.0f);
    cloth_->setSleepAfterCount(0xFFFFFFFFu);  // never asleep while timed
    solver_ = factory_->createSolver();
    solver_->addCloth(cloth_);
    constraints_ = static_cast<int>(links.size());
    phases_ = static_cast<int>(phases.size());
  }

  void step() override {
    solver_->beginSimulation(kTimestep);
    for (int chunk = 0; chunk < solver_->getSimulationChunkCount(); ++chunk) solver_->simulateChunk(chunk);
    solver_->endSimulation();
  }

  void positions(std::vector<drape::Vec3>& out) const override {
    const nv::cloth::MappedRange<const physx::PxVec4> particles =
        static_cast<const nv::cloth::Cloth*>(cloth_)->getCurrentParticles();
    out.resize(particles.size());
    for (std::uint32_t v = 0; v < particles.size(); ++v) out[v] = {particles[v].x, particles[v].y, particles[v].z};
  }

  int constraints() const override { return constraints_; }

  std::string note() const override {
    return "10 iterations = 10 substeps (integrate 1/600 s + 1 sweep), " + std::to_string(phases_) +
           " phases of independent links (SSE2 kernel)" + (tethers_ ? ", tethers on" : ", no tethers");
  }

 private:
  nv::cloth::Factory* factory_ = nullptr;
  nv::cloth::Fabric* fabric_ = nullptr;
  nv::cloth::Cloth* cloth_ = nullptr;
  nv::cloth::Solver* solver_ = nullptr;
  bool tethers_ = true;
  int constraints_ = 0;
  int phases_ = 0;
};

}  // namespace

std::unique_ptr<PeerEngine> makeNvClothEngine(bool tethers) { return std::make_unique<NvClothEngine>(tethers); }

}  // namespace peers
