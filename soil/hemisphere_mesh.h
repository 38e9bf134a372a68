#pragma once
// A hemisphere of trilinear hexahedra, z <= 0, with a flat free surface z = 0 and a
// spherical border of radius R: a half-cube divided into n x n x n/2 cells and mapped onto the
// half-ball, keeping the surface plane flat and sending the cube's sides onto the sphere.
// The map is the "spherified cube" blended 9:1 with the identity, since fully spherified the
// cells at the cube's corners flatten to nothing: the border is spherical at the middle of
// each cube face and bulges to 1.07 R towards the corners. Cells are 2R/n along the axes.
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "surface_load.h"

namespace soil {

struct BorderFace {
  std::array<int, 4> nodes;
};

struct HemisphereMesh {
  double radius = 0;  // of the border at the middle of the cube's faces; up to 1.07 R elsewhere
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 8>> elements;  // hex8 node order, see hex8_element.h
  std::vector<SurfaceFace> surface;          // faces on z = 0
  std::vector<BorderFace> border;            // faces on the sphere
};

// n: cells across the diameter (even, at least 4).
HemisphereMesh make_hemisphere_mesh(double radius, int n);

// The cell count across the diameter for a target element size at the centre.
int cells_for(double radius, double element_size);

}  // namespace soil
