// Jolt's soft body in drape_peers, through its public API: SoftBodySharedSettings with the cloth's
// vertices, faces and exactly its links as edge constraints (or, with --jolt-own-constraints, the
// edges Jolt's CreateConstraints picks from the faces), Optimize() to group them, and one body in a
// PhysicsSystem stepped by JobSystemSingleThreaded (one thread: the caller's).
//
// Jolt's "iterations" (SoftBodyCreationSettings::mNumIterations) are XPBD substeps: 10 per 1/60 s
// step, each integrating over 1/600 s and then sweeping every edge once. Its edges take an XPBD
// compliance (--jolt-compliance, default 0: rigid like the others). Measured here: the curtain with
// the same links comes apart after about 10 s at N = 30 and within a second or two from N = 128 on,
// with or without a compliance (1e-8 .. 1e-3 m/N tried) or linear damping; with its own
// CreateConstraints links (which add skip-one links) N = 30 holds but N >= 128 still diverges. The
// timings stand (the same work is done per step), the stretch column shows the state. Jolt must be
// compiled with the defines and instruction-set flags its library was built with (the peer_jolt
// target in bench/peers/CMakeLists.txt gives both); JPH::VerifyJoltVersionID() checks the defines.

#include <Jolt/Jolt.h>
// Jolt's own headers after Jolt.h, which they need first.
#include <Jolt/Core/Factory.h>
#include <Jolt/Core/JobSystemSingleThreaded.h>
#include <Jolt/Core/TempAllocator.h>
#include <Jolt/Physics/Body/BodyInterface.h>
#include <Jolt/Physics/Body/BodyLock.h>
#include <Jolt/Physics/PhysicsSettings.h>
#include <Jolt/Physics/PhysicsSystem.h>
#include <Jolt/Physics/SoftBody/SoftBodyCreationSettings.h>
#include <Jolt/Physics/SoftBody/SoftBodyMotionProperties.h>
#include <Jolt/Physics/SoftBody/SoftBodySharedSettings.h>
#include <Jolt/RegisterTypes.h>

#include <cfloat>
#include <cstdio>
#include <cstdlib>

#include "peers/peer_engine.h"

namespace peers {

namespace {

// One object layer and one broad-phase layer: there is nothing for the cloth to collide with.
class OneBroadPhaseLayer final : public JPH::BroadPhaseLayerInterface {
 public:
  JPH::uint GetNumBroadPhaseLayers() const override { return 1; }
  JPH::BroadPhaseLayer GetBroadPhaseLayer(JPH::ObjectLayer) const override { return JPH::BroadPhaseLayer(0); }
#if defined(JPH_EXTERNAL_PROFILE) || defined(JPH_PROFILE_ENABLED)
  const char* GetBroadPhaseLayerName(JPH::BroadPhaseLayer) const override { return "cloth"; }
#endif
};

class AllCollideWithBroadPhase final : public JPH::ObjectVsBroadPhaseLayerFilter {};
class AllCollide final : public JPH::ObjectLayerPairFilter {};

// Jolt's allocator, factory and types are process-wide: set up once.
void initializeJolt() {
  static const bool initialized = [] {
    JPH::RegisterDefaultAllocator();
    if (!JPH::VerifyJoltVersionID()) {
      std::fprintf(stderr, "drape_peers: Jolt's headers and library were built with different defines\n");
      std::exit(1);
    }
    JPH::Factory::sInstance = new JPH::Factory();
    JPH::RegisterTypes();
    return true;
  }();
  (void)initialized;
}

// Made first among JoltEngine's members: the temp allocator and the job system below allocate
// through Jolt's allocator hooks, which initializeJolt() sets.
struct JoltInitialized {
  JoltInitialized() { initializeJolt(); }
};

class JoltEngine final : public PeerEngine {
 public:
  JoltEngine(float compliance, bool ownConstraints) : compliance_(compliance), ownConstraints_(ownConstraints) {
    // 16 bodies, default mutexes, 64 body pairs, 64 contacts: room for the one soft body.
    system_.Init(16, 0, 64, 64, layers_, broadPhaseFilter_, pairFilter_);
    system_.SetGravity(JPH::Vec3(0.0f, kGravity, 0.0f));
  }
  ~JoltEngine() override {
    if (!body_.IsInvalid()) {
      system_.GetBodyInterface().RemoveBody(body_);
      system_.GetBodyInterface().DestroyBody(body_);
    }
  }
  JoltEngine(const JoltEngine&) = delete;
  JoltEngine& operator=(const JoltEngine&) = delete;

  std::string name() const override { return "jolt"; }
  int threads() const override { return 1; }

  void build(const PeerCloth& cloth) override {
    JPH::Ref<JPH::SoftBodySharedSettings> shared = new JPH::SoftBodySharedSettings;
    const std::vector<bool> pinned = cloth.pinMask();
    for (std::size_t v = 0; v < cloth.positions.size(); ++v) {
      const drape::Vec3 p = cloth.positions[v];
      shared->mVertices.emplace_back(JPH::Float3(p.x, p.y, p.z), JPH::Float3(0.0f, 0.0f, 0.0f),
                                     pinned[v] ? 0.0f : 1.0f / cloth.masses[v]);  // inverse mass 0: kinematic
    }
    for (std::size_t k = 0; k + 2 < cloth.triangles.size(); k += 3) {
      shared->AddFace(
          JPH::SoftBodySharedSettings::Face(cloth.triangles[k], cloth.triangles[k + 1], cloth.triangles[k + 2]));
    }
    if (ownConstraints_) {
      // Jolt's own way from the faces: an edge per triangle side and a shear edge across every pair
      // of triangles that forms a quad -- on the checkerboard grid also across the structural
      // edges, which gives skip-one links (i,j)-(i+2,j), (i,j)-(i,j+2) the others do not have.
      const JPH::SoftBodySharedSettings::VertexAttributes attributes(compliance_, compliance_, FLT_MAX);
      shared->CreateConstraints(&attributes, 1, JPH::SoftBodySharedSettings::EBendType::None);
    } else {
      for (const Link& link : cloth.links()) shared->mEdgeConstraints.emplace_back(link.a, link.b, compliance_);
      shared->CalculateEdgeLengths();
    }
    shared->Optimize();  // groups of edges that can run in parallel, in Jolt's order

    JPH::SoftBodyCreationSettings settings(shared, JPH::RVec3::sZero(), JPH::Quat::sIdentity(), 0);
    settings.mNumIterations = kIterations;
    settings.mLinearDamping = 0.0f;
    settings.mGravityFactor = 1.0f;
    settings.mPressure = 0.0f;
    settings.mAllowSleeping = false;   // never asleep while timed
    settings.mUpdatePosition = false;  // pinned to the world: the body's frame stays at the origin
    body_ = system_.GetBodyInterface().CreateAndAddSoftBody(settings, JPH::EActivation::Activate);
    constraints_ = static_cast<int>(shared->mEdgeConstraints.size());
  }

  void step() override { system_.Update(kTimestep, 1, &temp_, &jobs_); }

  void positions(std::vector<drape::Vec3>& out) const override {
    const JPH::BodyLockRead lock(system_.GetBodyLockInterface(), body_);
    const JPH::Body& body = lock.GetBody();
    const auto& motion = static_cast<const JPH::SoftBodyMotionProperties&>(*body.GetMotionProperties());
    const JPH::RMat44 transform = body.GetCenterOfMassTransform();
    out.resize(motion.GetVertices().size());
    for (std::size_t v = 0; v < out.size(); ++v) {
      const JPH::RVec3 p = transform * motion.GetVertex(static_cast<JPH::uint>(v)).mPosition;
      out[v] = {static_cast<float>(p.GetX()), static_cast<float>(p.GetY()), static_cast<float>(p.GetZ())};
    }
  }

  int constraints() const override { return constraints_; }

  std::string note() const override {
    char text[128];
    std::snprintf(
        text, sizeof text, "10 iterations = 10 XPBD substeps (integrate 1/600 s + 1 sweep), compliance %g, %s",
        static_cast<double>(compliance_), ownConstraints_ ? "its own CreateConstraints links" : "the same links");
    return text;
  }

 private:
  JoltInitialized initialized_;
  float compliance_;
  bool ownConstraints_;
  OneBroadPhaseLayer layers_;
  AllCollideWithBroadPhase broadPhaseFilter_;
  AllCollide pairFilter_;
  JPH::PhysicsSystem system_;
  JPH::TempAllocatorImpl temp_{std::size_t{64} << 20};
  JPH::JobSystemSingleThreaded jobs_{JPH::cMaxPhysicsJobs};
  JPH::BodyID body_;
  int constraints_ = 0;
};

}  // namespace

std::unique_ptr<PeerEngine> makeJoltEngine(float compliance, bool ownConstraints) {
  return std::make_unique<JoltEngine>(compliance, ownConstraints);
}

}  // namespace peers
