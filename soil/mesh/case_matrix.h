#pragma once
// A field on the mesh's DOFs for every load case stepped together, one column per case. The
// ground is linear, so cases share the model, its stable step and each sweep through the
// stiffness (row-major columns side by side, so that one pass over K serves all of them).
#include <Eigen/Dense>

namespace soil {

using CaseMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace soil
