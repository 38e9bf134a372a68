#pragma once
// The node lines of the mesh's lattice: planes snapped to layer interfaces, cells split along
// the load path, every other line for a coarser level, and hexahedra oriented with det J > 0.
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace soil {

// The core's node planes below the surface: uniform, each interface within the core moved
// onto its nearest plane (so elements there are cut by no interface); `on_interface` marks
// those planes.
std::vector<double> core_depths(int cells, double depth, const std::vector<double>& interfaces,
                                std::vector<bool>& on_interface);

// Every other entry of `lines` from the first, and the last (a single step there if odd).
std::vector<int> every_other(const std::vector<int>& lines);

// first, first + 1, ..., last.
std::vector<int> counting(int first, int last);

// Orders a hexahedron's nodes so that det J > 0 (bottom and top faces swapped if not).
std::array<int, 8> positively(std::array<int, 8> e, const std::vector<Eigen::Vector3d>& nodes);

// Node lines with every cell for which `split_here(lo, hi)` holds cut into `pieces`; `base`
// lists the indices of the original lines among them.
template <class Predicate>
std::vector<double> split_cells(const std::vector<double>& lines, int pieces, Predicate split_here,
                                std::vector<int>& base) {
  std::vector<double> out{lines.front()};
  base.assign(1, 0);
  for (std::size_t c = 0; c + 1 < lines.size(); ++c) {
    const double lo = lines[c], hi = lines[c + 1];
    const int n = pieces > 1 && split_here(lo, hi) ? pieces : 1;
    for (int m = 1; m <= n; ++m) out.push_back(m == n ? hi : lo + (hi - lo) * m / n);
    base.push_back(static_cast<int>(out.size()) - 1);
  }
  return out;
}

}  // namespace soil
