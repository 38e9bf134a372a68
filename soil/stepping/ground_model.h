#pragma once
// The ground as spectral elements: the matrix-free stiffness of the unrelaxed viscoelastic
// ground, its diagonal mass, the border's dashpots and springs node by node on the GLL nodes
// of the spherical border (boundary/far_field_boundary.h), and u_y = 0 on a half mesh's
// symmetry plane. The static state is the relaxed ground's with infinite elements on the
// border (static_solve.h), and stepping holds their reaction less the springs' while springs
// and dashpots take the increments. With a
// perfectly matched layer in the outer shell (perfectly_matched_layer.h), stepping starts from
// rest instead and takes the loads' change from their initial state (the static state is added
// to the displacements outside): the layer's memory would drift under a held static field.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

#include "boundary/far_field_boundary.h"
#include "mesh/nodal_mesh.h"
#include "operator/elastic_operator.h"
#include "operator/viscoelastic_damping.h"
#include "setup/soil_profile.h"
#include "stepping/stepping_state.h"

namespace soil {

// The site's damping as fitted (site.damping_model, its band or reference frequency) for its
// largest xi, each layer scaling the weights by its own.
ViscoelasticDamping site_damping(const SoilProfile& site, double max_frequency);

class GroundModel {
 public:
  // Damping fitted over [1 Hz, max_frequency] to the ground's largest xi, scaled per layer.
  // With `owner` (element -> process), this process's part only (its elements, the nodes they
  // touch, its border nodes): for stepping; the static state and the step come from a whole
  // model.
  GroundModel(NodalMesh mesh, const SoilProfile& site, double max_frequency,
              const std::vector<int>& owner = {}, int rank = 0,
              const PerfectlyMatchedLayer& layer = {});

  const NodalMesh& mesh() const { return mesh_; }
  const ElasticOperator& stiffness() const { return stiffness_; }
  // The stiffness of the elements marked in `included` alone (this process's of them), with
  // the same material and, unless `without_layer`, layer: local time stepping's levels
  // (stepping/time_levels.h).
  // The elements marked in `elastic` take the site's given moduli and no memory.
  ElasticOperator part_stiffness(const std::vector<char>& included, bool without_layer = false,
                                 const std::vector<char>& elastic = {}) const;
  const ViscoelasticDamping& damping() const { return damping_; }
  // The unrelaxed material the stiffness takes at a point (valid while the model lives).
  MaterialAt material() const;
  const std::vector<BorderNode>& border() const { return border_; }  // this process's
  // y += (the infinite elements' stiffness less the springs') x: the static border's part,
  // row by row over the border's DOFs only.
  void add_far_field(const CaseMatrix& x, CaseMatrix& y) const;
  double far_field_diagonal(long dof) const { return far_field_static_.coeff(dof, dof); }
  int dofs() const { return stiffness_.dofs(); }
  const SoilProfile& site() const { return site_; }
  const std::vector<int>& constrained_dofs() const { return constrained_dofs_; }

  // y = K_U (x - s z) + springs x, one load case per column; while stepping with a layer,
  // its stretched stress in its elements (the memory advanced by one step).
  void internal_forces(const CaseMatrix& x, const CaseMatrix* z, CaseMatrix& y,
                       LayerState* layer = nullptr) const;

  // The layer's mass terms at a node of this process: rho (u'' + damping u' + stiffness u +
  // integral int u) per unit of its lumped mass.
  // The mass term's coefficients: a sphere's d + 2a, 2ad + a^2, a^2 d (of u', u, int u); a
  // box's those of perfectly_matched_layer.h, with its leaky integrals L u, L^2 u, L^3 u.
  struct LayerNode {
    int node;
    double damping, stiffness, integral;
    double second = 0, third = 0;  // of L^2 u, L^3 u (a box's)
  };
  const PerfectlyMatchedLayer& layer() const { return layer_; }
  const std::vector<LayerNode>& layer_nodes() const { return layer_nodes_; }
  // A hanging node's DOFs (among the constrained ones) set to its masters' interpolation.
  void fill_hanging(CaseMatrix& v) const {
    if (!mesh_.hanging.empty()) soil::fill_hanging(mesh_.hanging, v);
  }
  void fill_hanging(std::initializer_list<CaseMatrix*> fields) const {
    if (!mesh_.hanging.empty()) soil::fill_hanging(mesh_.hanging, fields);
  }
  void constrain(CaseMatrix& v) const {
    for (int d : constrained_dofs_) v.row(d).setZero();
  }

 private:
  NodalMesh mesh_;
  SoilProfile site_;
  ViscoelasticDamping damping_;
  ElasticOperator stiffness_;
  std::vector<BorderNode> border_;
  PerfectlyMatchedLayer layer_;
  std::vector<LayerNode> layer_nodes_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> far_field_static_;
  std::vector<long> border_dofs_;
  std::vector<int> constrained_dofs_;
  std::vector<int> owner_;
  int rank_ = 0;
};

}  // namespace soil
