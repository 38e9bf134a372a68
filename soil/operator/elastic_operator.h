#pragma once
// The spectral elements' stiffness, never assembled: K x element by element by sum
// factorisation (the reference gradient along each direction is a product with the 1D
// derivative matrix, (p+1)^4 operations instead of (p+1)^6), with the geometry and the
// moduli stored per GLL point. GLL quadrature on the nodes themselves makes the mass
// diagonal. Each element writes its forces into a buffer of its own and every node sums its
// elements' shares in the order of the elements' numbers, so results are bit-identical for
// any number of threads and of processes.
// How the shares are summed, exchanged among processes and given to a hanging node's masters:
// share_plan.h. The product is C^T K C on a field whose hanging nodes hold their
// interpolation (the callers keep them so); their own rows come out zero, and so does their
// mass.
//
// Memory variables of the viscoelastic ground act through a second field z: the stress is that
// of x less s(point) times that of z, s being each point's damping over the reference damping
// (one gradient more per element where the layers' damping differs; none where it does not).
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "boundary/perfectly_matched_layer.h"
#include "mesh/nodal_mesh.h"
#include "operator/element_kernel.h"
#include "operator/share_plan.h"

namespace soil {

struct PointMaterial {
  double lambda, mu;     // Lame moduli [Pa] (unrelaxed, for a viscoelastic ground)
  double density;        // [kg/m^3]
  double damping_scale;  // its damping over the reference damping
};
using MaterialAt = std::function<PointMaterial(const Eigen::Vector3d& point)>;

// The perfectly matched layer's stepping memory, one block per load case, and its profile
// for the step dt (ElasticOperator::start_layer).
struct LayerState {
  double dt = 0;
  std::vector<double> profile;             // per layer batch, layer_arrays x points x lanes
  std::vector<std::vector<float>> memory;  // per case, per layer batch, memory arrays
};

class ElasticOperator {
 public:
  // `owner` (element -> process, empty: all this one's; -2 - r: process r's, not in this
  // operator, which then covers part of the mesh and may hold no element here) and this
  // process's rank. With a
  // layer, the batches that hold a point inside it step its stress (apply with a LayerState).
  ElasticOperator(const NodalMesh& mesh, const MaterialAt& material,
                  const std::vector<int>& owner = {}, int rank = 0,
                  const PerfectlyMatchedLayer& layer = {});
  // The same with the elements marked in `elastic` (per element of the mesh) taking
  // `elastic_material` instead (local time stepping's substepped elements: no memory).
  ElasticOperator(const NodalMesh& mesh, const MaterialAt& material, const std::vector<int>& owner,
                  int rank, const PerfectlyMatchedLayer& layer, const std::vector<char>& elastic,
                  const MaterialAt& elastic_material);

  // y = K (x - s z) for fields of 3 DOFs per node (ux, uy, uz), node after node; `stride`
  // apart when they are columns of a row-major matrix of load cases. z may be null (s z = 0);
  // with one damping scale throughout, s is that number. Only this process's nodes of y are
  // written; x and z are read there only.
  void apply(const double* x, const double* z, double* y, long stride = 1) const;
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  // The same while stepping: in the layer's batches the stretched stress, its memory for
  // case `column` advanced by one step (call once per step and case).
  void apply(const double* x, const double* z, double* y, long stride, LayerState& layer,
             int column) const;
  // The layer's memory at rest for `cases` cases stepped at dt (empty without a layer).
  LayerState start_layer(double dt, int cases) const;
  int batches() const { return batches_; }
  int layer_batches() const {
    return static_cast<int>(layer_points_.size() / (3 * std::size_t(q_) * kernel_lanes));
  }

  const Eigen::VectorXd& lumped_mass() const { return mass_; }     // per DOF (this one's nodes)
  Eigen::VectorXd diagonal() const;                                // of K, per DOF (one process)
  const std::vector<int>& nodes() const { return plan_.nodes(); }  // this process's, ascending
  int dofs() const { return static_cast<int>(mass_.size()); }
  // Multiply-adds of one product, for reports and benchmarks.
  double operations_per_apply() const;

 private:
  void take_elements(const NodalMesh& mesh, const std::vector<int>& owner, int rank);
  // The owners with every batch of the mesh's that holds an element of the part taken whole.
  static std::vector<int> whole_batches(const std::vector<int>& owner);
  void store_layer(const NodalMesh& mesh, const PerfectlyMatchedLayer& layer);
  void run_kernel(const double* x, const double* z, double* y, long stride, LayerState* layer,
                  int column) const;
  // The geometry and moduli per point; returns each point's mass.
  std::vector<double> store_geometry(const NodalMesh& mesh, const MaterialAt& material,
                                     const std::vector<char>& elastic,
                                     const MaterialAt& elastic_material);

  int n_ = 0, q_ = 0, elements_ = 0, batches_ = 0;
  std::vector<int> elements_list_;  // this process's elements, ascending
  std::vector<char> active_;        // per element of the list: in the part (else no stiffness)
  std::vector<int> element_nodes_;  // theirs, q_ each
  std::vector<int> batch_nodes_;    // per batch of kernel_lanes elements, lane after lane
  std::vector<double> derivative_;  // D(i, m) at [i n + m]
  // Per batch, 11 arrays of q_ points x lanes: B(k, j) = w det J dxi_k/dx_j at [3 k + j], then
  // lambda / (w det J) and mu / (w det J) (operator/element_kernel.h).
  std::vector<double> geometry_;
  std::vector<double> scale_;  // per GLL point and lane, when the damping scale varies
  // The layer: per batch its slot among the layer's batches (-1: none), and per slot its
  // profile at every point and lane (start_layer adds the decays for a step).
  std::vector<int> layer_slot_;
  std::vector<double> layer_points_;  // per slot, 3 arrays (n_x, n_y, n_z) x points x lanes
  std::vector<double> layer_rates_;   // per slot, 2 arrays (d, a) x points x lanes
  bool layer_axes_ = false;           // a box's layer: layer_points_ hold d_x, d_y, d_z
  double layer_shift_ = 0;            // its frequency shift w0 [1/s]
  double uniform_scale_ = 1;
  Eigen::VectorXd mass_;
  SharePlan plan_;  // how the elements' shares become this process's nodal sums

  double& geometry(int e, int a, int p) {
    return geometry_[((static_cast<std::size_t>(e / kernel_lanes) * 11 + a) * q_ + p) *
                         kernel_lanes +
                     e % kernel_lanes];
  }
  double geometry(int e, int a, int p) const {
    return const_cast<ElasticOperator*>(this)->geometry(e, a, p);
  }
};

}  // namespace soil
