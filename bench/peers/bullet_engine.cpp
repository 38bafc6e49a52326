// Bullet's btSoftBody in drape_peers, configured as drape_bullet_peer configures it (bullet_peer.cpp
// says why each setting): nodes at the cloth's vertices, the cloth's links appended one by one in
// its order, its triangles as faces (as CreatePatch makes them), rigid material, 10 position
// sweeps, no velocity or drift sweeps, damping, drag, lift, pressure, pose matching or collisions.

#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include "peers/peer_engine.h"

namespace peers {

namespace {

class BulletEngine final : public PeerEngine {
 public:
  BulletEngine() {
    btSoftBodyWorldInfo& info = world_.getWorldInfo();
    info.m_gravity = btVector3(0, kGravity, 0);
    info.air_density = 0;
    info.water_density = 0;
    info.m_sparsesdf.Initialize();
    world_.setGravity(btVector3(0, kGravity, 0));
  }
  ~BulletEngine() override {
    if (body_ != nullptr) {
      world_.removeSoftBody(body_);
      delete body_;
    }
  }
  BulletEngine(const BulletEngine&) = delete;
  BulletEngine& operator=(const BulletEngine&) = delete;

  std::string name() const override { return "bullet"; }
  int threads() const override { return 1; }  // Bullet 3.24 has no threaded soft-body solver

  void build(const PeerCloth& cloth) override {
    std::vector<btVector3> nodes;
    std::vector<btScalar> masses;
    const std::vector<bool> pinned = cloth.pinMask();
    for (std::size_t v = 0; v < cloth.positions.size(); ++v) {
      nodes.emplace_back(cloth.positions[v].x, cloth.positions[v].y, cloth.positions[v].z);
      masses.push_back(pinned[v] ? 0 : cloth.masses[v]);  // mass 0: a fixed node
    }
    body_ = new btSoftBody(&world_.getWorldInfo(), static_cast<int>(nodes.size()), nodes.data(), masses.data());
    for (const Link& link : cloth.links()) body_->appendLink(static_cast<int>(link.a), static_cast<int>(link.b));
    for (std::size_t k = 0; k + 2 < cloth.triangles.size(); k += 3) {
      body_->appendFace(static_cast<int>(cloth.triangles[k]), static_cast<int>(cloth.triangles[k + 1]),
                        static_cast<int>(cloth.triangles[k + 2]));
    }
    btSoftBody::Config& cfg = body_->m_cfg;
    cfg.piterations = kIterations;
    cfg.viterations = 0;
    cfg.diterations = 0;
    cfg.citerations = 0;
    cfg.kDP = 0;
    cfg.kDG = 0;
    cfg.kLF = 0;
    cfg.kPR = 0;
    cfg.kVC = 0;
    cfg.kMT = 0;
    cfg.timescale = 1;
    cfg.collisions = 0;
    btSoftBody::Material& material = *body_->m_materials[0];
    material.m_kLST = 1;
    material.m_kAST = 1;
    material.m_kVST = 1;
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_.addSoftBody(body_);
  }

  // maxSubSteps = 0: one internal step of exactly kTimestep, no accumulator or interpolation.
  void step() override { world_.stepSimulation(kTimestep, 0); }

  void positions(std::vector<drape::Vec3>& out) const override {
    out.resize(static_cast<std::size_t>(body_->m_nodes.size()));
    for (int k = 0; k < body_->m_nodes.size(); ++k) {
      const btVector3& x = body_->m_nodes[k].m_x;
      out[static_cast<std::size_t>(k)] = {x.x(), x.y(), x.z()};
    }
  }

  int constraints() const override { return body_->m_links.size(); }

  std::string note() const override {
    return "1 integration + 10 sweeps in creation order, square-root-free length law, node tree refit";
  }

 private:
  // Members in the order Bullet needs them built.
  btSoftBodyRigidBodyCollisionConfiguration collision_;
  btCollisionDispatcher dispatcher_{&collision_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btSoftRigidDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &collision_};
  btSoftBody* body_ = nullptr;
};

}  // namespace

std::unique_ptr<PeerEngine> makeBulletEngine() { return std::make_unique<BulletEngine>(); }

}  // namespace peers
