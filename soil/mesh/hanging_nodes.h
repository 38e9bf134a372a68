#pragma once
// Nodes of fine cells that hang on a coarser neighbour's face (hemisphere_mesh.h's coarsening):
// not unknowns of their own but the coarse element's interpolation of its nodes there,
//   u_h = sum_m w_hm u_m,   w_hm = l_i(r_1) l_j(r_2) l_k(r_3) at the node's natural
// coordinates r in the coarse element (its basis restricted to the face: only the face's nodes
// weigh). So the field stays continuous across the non-conforming face, and the stiffness,
// mass, dashpots and loads of the constrained space are C^T (.) C with u = C u_masters: forces
// on a hanging node go to its masters with the same weights (as deal.II's constraints do).
#include <Eigen/Sparse>
#include <initializer_list>
#include <vector>

#include "mesh/case_matrix.h"

namespace soil {

struct NodalMesh;

struct HangingNode {
  int node;
  std::vector<int> masters;     // nodes of the coarse element's face, none hanging
  std::vector<double> weights;  // summing to 1
};

// Every hanging node of the mesh, by node number. A node on a coarse edge shared by several
// coarse elements takes the first element's weights (the same: only the edge's nodes weigh).
// `vertices`, when given, receives the same for the hexahedra's vertices (the fine cells'
// corners on coarse faces, each the coarse cell's trilinear interpolation of its corners).
std::vector<HangingNode> find_hanging_nodes(const NodalMesh& mesh,
                                            std::vector<HangingNode>* vertices = nullptr);

// v_h = sum_m w_hm v_m on every hanging node listed, every column (3 DOFs per node).
void fill_hanging(const std::vector<HangingNode>& hanging, CaseMatrix& v);
// The same for several fields of as many columns, in one pass.
void fill_hanging(const std::vector<HangingNode>& hanging,
                  std::initializer_list<CaseMatrix*> fields);

// C (3 DOFs per node): the identity on the free DOFs, the weights on the hanging ones' rows,
// so that C^T A C is A on the constrained space (a hanging DOF's row and column zero).
Eigen::SparseMatrix<double> constraint_matrix(const std::vector<HangingNode>& hanging, int nodes);

}  // namespace soil
