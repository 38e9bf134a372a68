#pragma once
// The ground as spectral elements: the matrix-free stiffness of the unrelaxed viscoelastic
// ground, its diagonal mass, the border's dashpots and springs node by node on the GLL nodes
// of the spherical border (tributary areas and normals from the faces' GLL quadrature), and
// u_y = 0 on a half mesh's symmetry plane. As with the hexahedra (finite_element_model.h), the
// static state is the relaxed ground's with infinite elements on the border, and stepping holds
// their reaction less the springs' while springs and dashpots take the increments. With a
// perfectly matched layer in the outer shell (perfectly_matched_layer.h), stepping starts from
// rest instead and takes the loads' change from their initial state (the static state is added
// to the displacements outside): the layer's memory would drift under a held static field.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

#include "elastic_operator.h"
#include "far_field_boundary.h"
#include "soil_profile.h"
#include "spectral_mesh.h"
#include "stepping_state.h"
#include "viscoelastic_damping.h"

namespace soil {

class SpectralModel {
 public:
  // Damping fitted over [1 Hz, max_frequency] to the ground's largest xi, scaled per layer.
  // With `owner` (element -> process), this process's part only (its elements, the nodes they
  // touch, its border nodes): for stepping; the static state and the step come from a whole
  // model.
  SpectralModel(SpectralMesh mesh, const SoilProfile& site, double max_frequency,
                const std::vector<int>& owner = {}, int rank = 0,
                const PerfectlyMatchedLayer& layer = {});

  const SpectralMesh& mesh() const { return mesh_; }
  const ElasticOperator& stiffness() const { return stiffness_; }
  const ViscoelasticDamping& damping() const { return damping_; }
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
  struct LayerNode {
    int node;
    double damping, stiffness, integral;  // d + 2a, 2ad + a^2, a^2 d
  };
  const PerfectlyMatchedLayer& layer() const { return layer_; }
  const std::vector<LayerNode>& layer_nodes() const { return layer_nodes_; }
  // A hanging node's DOFs (among the constrained ones) set to its masters' interpolation.
  void fill_hanging(CaseMatrix& v) const {
    if (!mesh_.hanging.empty()) soil::fill_hanging(mesh_.hanging, v);
  }
  void constrain(CaseMatrix& v) const {
    for (int d : constrained_dofs_) v.row(d).setZero();
  }

 private:
  SpectralMesh mesh_;
  SoilProfile site_;
  ViscoelasticDamping damping_;
  ElasticOperator stiffness_;
  std::vector<BorderNode> border_;
  PerfectlyMatchedLayer layer_;
  std::vector<LayerNode> layer_nodes_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> far_field_static_;
  std::vector<long> border_dofs_;
  std::vector<int> constrained_dofs_;
};

// The border's dashpots and springs at the GLL nodes of the border faces.
std::vector<BorderNode> spectral_border(const SpectralMesh& mesh, const SoilProfile& site);

// The relaxed ground's static displacement under f (one case per column), infinite elements on
// the border, by conjugate gradients (static_preconditioner.h) to a residual of `tolerance`
// times |f|. Throws std::runtime_error when it does not converge.
CaseMatrix solve_static(const SpectralModel& model, const CaseMatrix& f, double tolerance = 1e-8,
                        int* iterations = nullptr);

// The force the ground beyond the border keeps on the model while stepping from the static
// state u0: the infinite elements' reaction less the springs'.
CaseMatrix held_border_forces(const SpectralModel& model, const CaseMatrix& u0);

// The explicit step: 0.85 * 2 / w_max, w_max of M^-1 (K_U + springs) by power iteration.
double stable_time_step(const SpectralModel& model);

// Central differences from rest at `initial`, memory variables by the trapezoidal rule,
// dashpots node by node implicitly (they do not limit the step).
void run_spectral_explicit(const SpectralModel& model, double dt, double duration,
                           const CaseForces& forces, const StateSampler& sample,
                           const CaseMatrix& initial);

}  // namespace soil
