#include "boundary/far_field_boundary.h"

#include <map>

namespace soil {

Eigen::Matrix3d BorderNode::damping() const {
  const Eigen::Matrix3d nn = normal * normal.transpose();
  return normal_damping * nn + tangential_damping * (Eigen::Matrix3d::Identity() - nn);
}

Eigen::Matrix3d BorderNode::stiffness() const {
  const Eigen::Matrix3d nn = normal * normal.transpose();
  return normal_stiffness * nn + tangential_stiffness * (Eigen::Matrix3d::Identity() - nn);
}

std::vector<BorderNode> border_nodes(const NodalMesh& mesh, const SoilProfile& site) {
  const int n = mesh.order() + 1;
  const auto& x = mesh.basis.points;
  const auto& w = mesh.basis.weights;
  std::map<int, double> area;
  std::map<int, Eigen::Vector3d> normal;
  for (std::size_t f = 0; f < mesh.hex.border.size(); ++f) {
    std::array<Eigen::Vector3d, 4> c;
    for (int a = 0; a < 4; ++a) c[a] = mesh.hex.nodes[mesh.hex.border[f].nodes[a]];
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Eigen::Vector3d ds, dt;
        const Eigen::Vector3d p = bilinear_point(c, x[i], x[j], &ds, &dt);
        Eigen::Vector3d nw = w[i] * w[j] * ds.cross(dt);
        if (nw.dot(p - mesh.hex.centre) < 0) nw = -nw;  // outward whichever the numbering
        const int id = mesh.border_nodes[f][i + n * j];
        area[id] += nw.norm();
        normal.emplace(id, Eigen::Vector3d::Zero()).first->second += nw;
      }
  }
  // A hanging node's share of the border goes to its masters (lumped like the mass: C^T D C's
  // row sums), so that the dashpots and springs act on free nodes only.
  for (const HangingNode& h : mesh.hanging)
    if (auto it = area.find(h.node); it != area.end()) {
      for (std::size_t i = 0; i < h.masters.size(); ++i) {
        area[h.masters[i]] += h.weights[i] * it->second;
        normal.emplace(h.masters[i], Eigen::Vector3d::Zero()).first->second +=
            h.weights[i] * normal.at(h.node);
      }
      area.erase(h.node);
      normal.erase(h.node);
    }
  std::vector<BorderNode> border;
  for (const auto& [node, a] : area) {
    const Material& m = site.at(mesh.nodes[node].x(), mesh.nodes[node].y(), -mesh.nodes[node].z());
    // A box's border is not a sphere: each node takes the springs of its own distance.
    const double R = mesh.hex.shape == DomainShape::box
                         ? (mesh.nodes[node] - mesh.hex.centre).norm()
                         : mesh.hex.radius;
    const double rho = m.density, G = m.shear_modulus();
    border.push_back({node, normal.at(node).normalized(), a, rho * m.pressure_wave_speed * a,
                      rho * m.shear_wave_speed * a, 4 * G / R * a, 3 * G / R * a});
  }
  return border;
}

}  // namespace soil
