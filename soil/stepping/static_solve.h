#pragma once
// The static state: the relaxed ground under the initial loads, infinite elements on the
// border, and the reaction they keep on the model while it is stepped from that state.
#include "mesh/case_matrix.h"
#include "stepping/ground_model.h"

namespace soil {

// The relaxed ground's static displacement under f (one case per column), infinite elements on
// the border, by conjugate gradients (static_preconditioner.h) to a residual of `tolerance`
// times |f|. Throws std::runtime_error when it does not converge.
CaseMatrix solve_static(const GroundModel& model, const CaseMatrix& f, double tolerance = 1e-8,
                        int* iterations = nullptr);

// The force the ground beyond the border keeps on the model while stepping from the static
// state u0: the infinite elements' reaction less the springs'.
CaseMatrix held_border_forces(const GroundModel& model, const CaseMatrix& u0);

}  // namespace soil
