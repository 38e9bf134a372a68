#include "operator/coarse_stiffness.h"

#include <algorithm>

#include "boundary/infinite_element.h"
#include "mesh/hex8_element.h"

namespace soil {

Eigen::SparseMatrix<double> coarse_static_stiffness(const HexMesh& mesh, const SoilProfile& site,
                                                    const std::vector<int>& constrained) {
  const int dofs = 3 * static_cast<int>(mesh.nodes.size());
  std::vector<Eigen::Triplet<double>> k;
  k.reserve(mesh.elements.size() * 576);
  for (const auto& e : mesh.elements) {
    ElementNodes x;
    for (int i = 0; i < 8; ++i) x.row(i) = mesh.nodes[e[i]];
    ElementMatrix Ke = hex8_stiffness(x, [&](const Eigen::Vector3d& p) {
      const Material& m = site.at(p.x(), p.y(), -p.z());
      return isotropic_elasticity(m.lame_lambda(), m.shear_modulus());
    });
    Ke = 0.5 * (Ke + Ke.transpose()).eval();  // exactly symmetric, for the Cholesky factor
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            k.emplace_back(3 * e[a] + i, 3 * e[b] + j, Ke(3 * a + i, 3 * b + j));
  }
  Eigen::SparseMatrix<double> A(dofs, dofs);
  A.setFromTriplets(k.begin(), k.end());
  A += infinite_elements(mesh, site);
  std::vector<bool> fixed(dofs, false);
  for (int d : constrained) fixed[d] = true;
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it)
      if ((fixed[it.row()] || fixed[it.col()]) && it.row() != it.col()) it.valueRef() = 0;
  A.prune(0.0);
  return A;
}

}  // namespace soil
