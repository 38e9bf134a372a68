#pragma once
// A hemisphere of trilinear hexahedra below a flat free surface z = 0, with a spherical border
// of radius R around a centre on the surface: an "O-grid". A core box of half-width a
// (= core_fraction R, to depth a) is cut into cubes of the element size; from its five
// buried faces, radial layers of cells reach out to the sphere. Every cell is well shaped (no
// cube corner is forced onto the sphere), the core's horizontal node planes sit on the layer
// interfaces, and the free surface stays a node plane. In the shell the cells widen with the
// radius across the direction of travel of waves from the centre, and keep the element size
// along it (up to the blend radius, then in spherical layers). With `half`, only y >= centre.y is
// built: the symmetry plane of loads symmetric about the vehicle's centre line.
// Along the load path the core's cells are split across it: each column of core cells whose
// y-range meets a wheel's lateral band is cut `path_split` times along y. The node planes run
// through the whole core and on through the shell, so the mesh stays conforming; halved, the
// cells are no thinner than the shell's thinnest, which set the explicit step already.
// Below each of `coarsening_depths` (ground at least twice as fast as above it) the cells are
// twice as large again every way: 2 x 2 x 2 of the level above's lattice in the core, two
// layers by two lines in the shell; as many levels as reduce the cell count (each needs the
// core's cell count a multiple of 2^L). Where levels meet the mesh does not conform: the fine
// cells' corners on a coarse face lie on its map (so the faces match), and their nodes hang on
// the coarse face's (hanging_nodes.h).
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "mesh/hex_mesh.h"

namespace soil {

struct MeshSpec {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // on the surface
  double radius = 0;                                 // of the spherical border [m]
  double element_size = 0;                           // in the core [m]
  std::vector<double> interfaces;                    // depths of layer interfaces [m]
  bool half = false;                                 // keep y >= centre.y only
  double core_fraction = 0.45;                       // a / R
  // Where the rays' blend from the core's faces to a sphere ends (0: at the border); beyond,
  // concentric spherical layers of the element size reach the border. Two meshes of one
  // blend radius share every cell inside it (the border test's larger domain).
  double blend_radius = 0;
  // Finer cells along the load path (none when path_split is 1).
  std::vector<std::array<double, 2>> path_bands;  // [y_min, y_max] the tyres cover [m]
  int path_split = 1;                             // pieces per split cell
  // Cells twice as large again below the core's first node plane at or below each depth [m]
  // (ascending; none: one size throughout).
  std::vector<double> coarsening_depths;
};

// Throws std::invalid_argument for a radius or size that are not positive.
HexMesh make_hemisphere_mesh(const MeshSpec& spec);
// Moves the cells reaching beyond `radius` from the centre (the absorbing layer's) after the
// others (move_cells_last).
void move_outer_cells_last(HexMesh& mesh, double radius);
// How many hexahedra it would have (cheap: for estimates before building).
long hemisphere_element_count(const MeshSpec& spec);

}  // namespace soil
