#pragma once
// Stiff elements stepped implicitly inside the explicit scheme (an implicit-explicit
// partition by elements, after Hughes & Liu 1978). A thin stiff layer (asphalt under the
// road), a concrete barrier or slab, or a sliver of ground beside a feature's plane would set
// the one step of central differences for the whole model. Their stiffness K_I is instead
// taken by the trapezoidal rule (Newmark beta 1/4) within the leapfrog step:
//   (M + dt/2 C + dt^2/4 K_I) (v+ - v-) = dt (f - K u - C v-),
// K the whole stiffness (explicit and implicit) at u, C the border's dashpots and the
// absorbing layer's node damping. It is central differences with the mass M + dt^2/4 K_I, so
// undamped it keeps a discrete energy, and is stable while dt^2/4 K_E < M: the explicit
// elements alone set the step. The system couples the implicit elements' unknowns only; it is
// factorised once (CHOLMOD) and solved at each step for every load case, on every process
// alike (each supplies the residual of the unknowns it holds), so that any number of processes
// gives the same bits; or, where the partition put every element that reaches its unknowns on
// one process (simulation/run_model.h), by that one alone.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <vector>

#include "mesh/nodal_mesh.h"
#include "setup/soil_profile.h"
#include "stepping/ground_model.h"

namespace soil {

struct ImplicitChoice {
  std::vector<char> element;  // per element: stepped implicitly
  int elements = 0;           // how many
  double step = 0;            // the step the explicit rest allows [s] (0: none chosen)
  double estimated_speedup = 1;
  bool active() const { return elements > 0; }
};

// The elements whose own step (time_levels.h's estimate) lies below a threshold, for the
// threshold that steps the model at the least cost per simulated second, an implicit
// element's share of the solve counted as `solve_cost` element evaluations (at 300 of them;
// more fill more), the step at most 1/40 of the period of `max_frequency`; none unless that
// gains. `stable_step` is the whole model's. The default is measured: the factor holds
// 120-155 thousand entries per implicit element on thin layers and walls (a paved road, a
// concrete barrier), each read twice per solve at about 1.1 ns an entry on one core, where an
// element's stiffness product takes about 3.2 us on two.
ImplicitChoice choose_implicit_elements(const NodalMesh& mesh, const SoilProfile& site,
                                        double stable_step, double max_frequency,
                                        double solve_cost = 50);

// The elements whose estimated step lies below (a margin above) `step`: implicit for a run
// that asks for that step.
ImplicitChoice implicit_elements_below(const NodalMesh& mesh, const SoilProfile& site,
                                       double stable_step, double step);

// The largest stable step with the elements of `implicit` taken implicitly: that of the
// explicit elements' stiffness with the whole mass.
double implicit_explicit_stable_step(const GroundModel& whole, const std::vector<char>& implicit);

class ImplicitSystem {
 public:
  // From the whole model (on every process: the same bits): the unknowns the marked elements
  // reach (hanging nodes by their masters, constrained DOFs left out) and their system at dt.
  ImplicitSystem(const GroundModel& whole, const std::vector<char>& implicit, double dt);
  ~ImplicitSystem();
  ImplicitSystem(ImplicitSystem&&) noexcept;

  double dt() const { return dt_; }
  int size() const { return static_cast<int>(dofs_.size()); }
  // The system's DOFs (3 node + component), ascending; and per DOF of the mesh its index
  // there (-1: explicit).
  const std::vector<long>& dofs() const { return dofs_; }
  int index(long dof) const { return index_[dof]; }
  const std::vector<int>& nodes() const { return nodes_; }  // nodes with a system DOF
  // The dashpots' and the absorbing layer's damping C at nodes()[i] (in the system).
  const Eigen::Matrix3d& node_damping(std::size_t i) const { return node_damping_[i]; }
  int factor_nonzeros() const { return nonzeros_; }
  // b (size() x cases) := A^-1 b.
  void solve(Eigen::MatrixXd& b) const;

 private:
  void factorise(const Eigen::SparseMatrix<double>& A);

  double dt_;
  std::vector<long> dofs_;
  std::vector<int> index_, nodes_;
  std::vector<Eigen::Matrix3d> node_damping_;
  int nonzeros_ = 0;
  struct Factor;
  std::unique_ptr<Factor> factor_;
};

}  // namespace soil
