#include "operator/static_preconditioner.h"

#include <Eigen/CholmodSupport>
#include <stdexcept>

#include "operator/coarse_stiffness.h"
#include "operator/single_threaded_blas.h"

namespace soil {

struct StaticPreconditioner::Coarse {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> factor;
  std::vector<int> constrained;  // vertex DOFs
};

StaticPreconditioner::StaticPreconditioner(const NodalMesh& m, const SoilProfile& site,
                                           const Eigen::VectorXd& diagonal,
                                           const std::vector<int>& constrained)
    : inverse_diagonal_(diagonal.cwiseInverse()), coarse_(std::make_unique<Coarse>()) {
  single_threaded_blas();
  for (int d : constrained) inverse_diagonal_[d] = 0;
  // P: each GLL node's trilinear weights on its first element's vertices.
  static constexpr int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                     {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int n = m.order() + 1, q = m.nodes_per_element();
  const int fine = 3 * static_cast<int>(m.nodes.size()),
            vertices = 3 * static_cast<int>(m.hex.nodes.size());
  std::vector<char> done(m.nodes.size(), 0);
  std::vector<Eigen::Triplet<double>> p;
  const auto& x = m.basis.points;
  for (int e = 0; e < m.elements(); ++e)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int node = m.element_nodes[std::size_t(e) * q + i + n * (j + n * k)];
          if (done[node]) continue;
          done[node] = 1;
          for (int a = 0; a < 8; ++a) {
            const double w =
                0.125 * (1 + sign[a][0] * x[i]) * (1 + sign[a][1] * x[j]) * (1 + sign[a][2] * x[k]);
            if (w != 0)
              for (int c = 0; c < 3; ++c)
                p.emplace_back(3 * node + c, 3 * m.hex.elements[e][a] + c, w);
          }
        }
  interpolation_.resize(fine, vertices);
  interpolation_.setFromTriplets(p.begin(), p.end());
  // On a coarsened mesh, the trilinear level conforming too: its hanging vertices follow their
  // coarse cells' corners (C_v), A_c = C_v' A C_v (their own rows the identity), P C_v.
  Eigen::SparseMatrix<double> conforming;
  if (!m.hanging_vertices.empty()) {
    conforming = constraint_matrix(m.hanging_vertices, static_cast<int>(m.hex.nodes.size()));
    interpolation_ = Eigen::SparseMatrix<double, Eigen::RowMajor>(interpolation_ * conforming);
  }
  // A_c: the hexahedra's stiffness with the infinite elements; constrained DOFs decoupled
  // (the vertices keep their numbers among the GLL nodes).
  for (int d : constrained)
    if (d / 3 < static_cast<int>(m.hex.nodes.size())) coarse_->constrained.push_back(d);
  Eigen::SparseMatrix<double> A = coarse_static_stiffness(m.hex, site, coarse_->constrained);
  if (!m.hanging_vertices.empty()) {
    A = Eigen::SparseMatrix<double>(conforming.transpose() * A * conforming);
    for (const HangingNode& h : m.hanging_vertices)
      for (int c = 0; c < 3; ++c) A.coeffRef(3 * h.node + c, 3 * h.node + c) = 1;
  }
  coarse_->factor.compute(A);
  if (coarse_->factor.info() != Eigen::Success)
    throw std::runtime_error("static preconditioner: the coarse factorisation failed");
}

StaticPreconditioner::~StaticPreconditioner() = default;

void StaticPreconditioner::apply(const CaseMatrix& r, CaseMatrix& z) const {
  z = inverse_diagonal_.asDiagonal() * r;
  for (Eigen::Index j = 0; j < r.cols(); ++j) {
    Eigen::VectorXd coarse = interpolation_.transpose() * r.col(j);
    for (int d : coarse_->constrained) coarse[d] = 0;
    Eigen::VectorXd correction = coarse_->factor.solve(coarse);
    for (int d : coarse_->constrained) correction[d] = 0;
    z.col(j) += interpolation_ * correction;
  }
}

}  // namespace soil
