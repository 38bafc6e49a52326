// drape in drape_peers: the curtain as the library's own grid (curtain.h's ClothDef, exactly what
// drape_curtain_bench times), a mesh as a MeshClothDef with the same masses the other engines get.

#include <cstdio>
#include <optional>

#include "curtain.h"
#include "drape/drape.h"
#include "peers/peer_engine.h"

namespace peers {

namespace {

class DrapeEngine final : public PeerEngine {
 public:
  DrapeEngine(int threads, bool tethers, bool substeps)
      : world_(worldDef(threads, substeps)), tethers_(tethers), substeps_(substeps) {}

  std::string name() const override { return substeps_ ? "drape-sub" : "drape"; }
  int threads() const override { return world_.threadCount(); }

  void build(const PeerCloth& cloth) override {
    vertices_ = cloth.positions.size();
    if (cloth.gridN > 0) {
      drape::ClothDef def = curtain::clothDef(cloth.gridN, false);
      def.tethers = tethers_;
      id_ = world_.addCloth(def);
    } else {
      drape::MeshClothDef def;
      def.positions = cloth.positions;
      def.triangles = cloth.triangles;
      def.vertexMasses = cloth.masses;  // the masses every engine gets (drape's own spread is the same rule)
      def.pinned = cloth.pinned;
      def.structural = {true, 1.0f, 0.0f};  // rigid, as the curtain
      def.shear = {true, 1.0f, 0.0f};
      def.bend = {false, 1.0f, 0.0f};
      def.tethers = tethers_;
      id_ = world_.addCloth(def);
    }
    const drape::ClothCounts counts = world_.clothCounts(*id_);
    constraints_ = curtain::constraintCount(counts);
    // The links drape built must be the ones the other engines are given (its grid counts both
    // diagonals as shear, as the peer curtain does; a mesh, the other diagonal of every quad).
    const int structural = counts.constraints[static_cast<int>(drape::ConstraintKind::Structural)];
    const int shear = counts.constraints[static_cast<int>(drape::ConstraintKind::Shear)];
    if (structural != static_cast<int>(cloth.structural.size()) || shear != static_cast<int>(cloth.shear.size())) {
      std::fprintf(stderr, "drape_peers: %s: drape built %d structural and %d shear links, the peers get %zu and %zu\n",
                   cloth.name.c_str(), structural, shear, cloth.structural.size(), cloth.shear.size());
    }
  }

  void step() override { world_.step(); }

  void positions(std::vector<drape::Vec3>& out) const override {
    const drape::ClothView view = world_.cloth(*id_);
    out.resize(vertices_);
    for (std::size_t v = 0; v < vertices_; ++v) {
      const std::uint32_t k = view.vertexParticle.empty() ? static_cast<std::uint32_t>(v) : view.vertexParticle[v];
      out[v] = {view.x[k], view.y[k], view.z[k]};
    }
  }

  int constraints() const override { return constraints_; }

  std::string note() const override {
    const std::string solve = substeps_ ? "10 substeps (integrate 1/600 s + 1 sweep), as NvCloth and Jolt"
                                        : "1 integration + 10 Gauss-Seidel sweeps";
    return solve + " in colour batches" + (tethers_ ? ", tethers on" : ", no tethers");
  }

 private:
  // The curtain's settings (curtain.h), or the same 10 sweeps as 10 substeps of one sweep each.
  static drape::WorldDef worldDef(int threads, bool substeps) {
    drape::WorldDef def = curtain::worldDef(threads);
    if (substeps) {
      def.solver.substeps = kIterations;
      def.solver.iterations = 1;
    }
    return def;
  }

  drape::World world_;
  bool tethers_;
  bool substeps_;
  std::optional<drape::ClothId> id_;
  std::size_t vertices_ = 0;
  int constraints_ = 0;
};

}  // namespace

std::unique_ptr<PeerEngine> makeDrapeEngine(int threads, bool tethers, bool substeps) {
  return std::make_unique<DrapeEngine>(threads, tethers, substeps);
}

}  // namespace peers
