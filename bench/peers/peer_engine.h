#pragma once
/// \file peer_engine.h
/// What drape_peers asks of every engine it compares (drape, Bullet, NvCloth, Jolt): build one cloth
/// from a PeerCloth, step it by one 1/60 s step, and hand back its positions in the cloth's vertex
/// order. One file per engine implements it (drape_engine.cpp, bullet_engine.cpp,
/// nvcloth_engine.cpp, jolt_engine.cpp), so that each engine's headers and compile flags stay in
/// its own file; the driver (peer_driver.cpp) times them all the same way.

#include <memory>
#include <string>
#include <vector>

#include "drape/math.h"
#include "peers/peer_cloth.h"

namespace peers {

/// One engine holding one cloth. Made fresh for every cloth, built once, then stepped.
class PeerEngine {
 public:
  virtual ~PeerEngine() = default;

  /// Short name for the table: "drape", "bullet", "nvcloth", "jolt".
  virtual std::string name() const = 0;
  /// Threads that step the cloth.
  virtual int threads() const = 0;
  /// Empty when the engine can simulate the cloth; otherwise why not (NvCloth: 16-bit indices).
  virtual std::string cannotSimulate(const PeerCloth& cloth) const {
    (void)cloth;
    return {};
  }
  /// Builds the cloth: cloth.positions at rest, cloth.pinned fixed, cloth.masses, the links of
  /// cloth.links (or as near as the engine allows: see note()), gravity, kIterations per step.
  virtual void build(const PeerCloth& cloth) = 0;
  /// One step of kTimestep seconds.
  virtual void step() = 0;
  /// Current positions, one per vertex of the cloth, metres.
  virtual void positions(std::vector<drape::Vec3>& out) const = 0;
  /// Distance constraints the engine solves per iteration (for ns per constraint-iteration).
  virtual int constraints() const = 0;
  /// What this engine does differently from the others on this cloth, for the table's notes.
  virtual std::string note() const { return {}; }
};

/// drape on `threads` threads; tethers as the library's default unless `tethers` is false; with
/// `substeps`, its 10 sweeps a step as 10 substeps of one sweep (NvCloth's and Jolt's way).
std::unique_ptr<PeerEngine> makeDrapeEngine(int threads, bool tethers, bool substeps = false);
#if defined(DRAPE_PEER_BULLET)
/// Bullet's btSoftBody in a btSoftRigidDynamicsWorld (one thread).
std::unique_ptr<PeerEngine> makeBulletEngine();
#endif
#if defined(DRAPE_PEER_NVCLOTH)
/// NvCloth's CPU solver (its Factory, Fabric, Cloth and Solver), one thread; with tethers as drape's or none.
std::unique_ptr<PeerEngine> makeNvClothEngine(bool tethers);
#endif
#if defined(DRAPE_PEER_JOLT)
/// Jolt's soft body in a PhysicsSystem with its single-threaded job system; `compliance` (m/N) on
/// every edge; ownConstraints: the edges of Jolt's CreateConstraints instead of the cloth's links.
std::unique_ptr<PeerEngine> makeJoltEngine(float compliance, bool ownConstraints);
#endif

}  // namespace peers
