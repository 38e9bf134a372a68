#include "mesh/lattice_lines.h"

#include <cmath>

#include "mesh/hex8_element.h"

namespace soil {

std::vector<double> core_depths(int cells, double depth, const std::vector<double>& interfaces,
                                std::vector<bool>& on_interface) {
  std::vector<double> z(cells + 1);
  std::vector<bool> snapped(cells + 1);
  on_interface.assign(cells + 1, false);
  for (int k = 0; k <= cells; ++k) z[k] = depth * k / cells;
  snapped[0] = snapped[cells] = true;
  for (double d : interfaces) {
    const int k = static_cast<int>(std::lround(d / (depth / cells)));
    if (d > 0 && d < depth && !snapped[k]) z[k] = d, snapped[k] = on_interface[k] = true;
  }
  return z;
}

std::vector<int> every_other(const std::vector<int>& lines) {
  std::vector<int> out;
  for (std::size_t i = 0; i < lines.size(); i += 2) out.push_back(lines[i]);
  if (out.back() != lines.back()) out.push_back(lines.back());
  return out;
}

std::vector<int> counting(int first, int last) {
  std::vector<int> out;
  for (int i = first; i <= last; ++i) out.push_back(i);
  return out;
}

std::array<int, 8> positively(std::array<int, 8> e, const std::vector<Eigen::Vector3d>& nodes) {
  ElementNodes x;
  for (int i = 0; i < 8; ++i) x.row(i) = nodes[e[i]];
  const Eigen::Vector3d a = x.row(1) - x.row(0), b = x.row(3) - x.row(0), c = x.row(4) - x.row(0);
  if (a.cross(b).dot(c) < 0) std::swap(e[1], e[3]), std::swap(e[5], e[7]);
  return e;
}

}  // namespace soil
