#pragma once
// A box of hexahedra under a flat free surface z = 0: the layout of SPECFEM3D's internal mesher
// and of sw4, for a perfectly matched layer on its sides and bottom (boundary/
// perfectly_matched_layer.h). Its cells are a lattice of x, y and z node planes, so every
// horizontal layer interface is a node plane through the whole box, core and absorbing layer
// alike: no cell is cut by an interface. Below each of `coarsening_depths` the cells are twice
// as large every way (every second x and y plane of the level above; z planes of twice the
// spacing), and in each `refined` region near the surface they are halved along each direction
// in which they are thicker than 0.32 of the element size (the near field of the tyres; a thin
// layer's cells keep their thickness, which sets the step); where sizes meet the mesh does not
// conform and the finer cells' nodes hang on the coarser faces (hanging_nodes.h). With `half`, only
// y >= centre.y is built: the symmetry plane of loads symmetric about the vehicle's centre line. An
// embankment or a cutting (topography.h) shapes the surface across the road; the surface faces are
// then the crest or floor, the slopes and the ground beyond, each face counter-clockwise seen from
// above.
#include <Eigen/Dense>
#include <vector>

#include "mesh/hex_mesh.h"
#include "mesh/topography.h"

namespace soil {

// Cells of the surface level whose centres lie in x_min..x_max, y_min..y_max and above `depth`.
struct RefinedRegion {
  double x_min, x_max, y_min, y_max, depth;
};

// A box of no ground (an open trench): cells whose centres lie in it are left out.
struct VoidRegion {
  double x_min, x_max, y_min, y_max, depth;  // from the surface down to depth
};

// A feature's depth (a block's top or bottom, a trench's floor) over its plan. It takes a node
// plane through the whole box, as an interface does, unless that plane would make the cells
// beside it thinner than the refined cells' halving threshold (0.32 of an element: a 0.4 m slab's
// bottom would set the step of the whole model); then the plane ends beside the feature: only
// the columns under its plan are cut there, after the halving near the loads and features, and
// the neighbours' cells span it, the cut cells' nodes hanging on their faces (one level finer).
struct FeatureDepth {
  double depth, x_min, x_max, y_min, y_max;
};

// A layer interface that dips: the plane through `depth` at x = y = 0 (one of the spec's
// interfaces), deeper by `gradient` per metre along x and y.
struct DippingPlane {
  double depth;
  Eigen::Vector2d gradient;
};

struct BoxSpec {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // on the surface
  double half_length = 0;                            // along x, each side [m]
  double half_width = 0;                             // along y, each side (or the kept one) [m]
  double depth = 0;                                  // [m]
  double element_size = 0;                           // at the surface [m]
  std::vector<double> interfaces;                    // depths of layer interfaces [m]
  bool half = false;                                 // keep y >= centre.y only
  std::vector<double> coarsening_depths;             // ascending [m]
  std::vector<RefinedRegion> refined;
  // The features' faces (site.features): the nearest x and y node planes of the lattice move
  // onto them, so that no cell is cut by one; their tops and bottoms are `feature_depths`.
  std::vector<double> x_planes, y_planes;
  std::vector<VoidRegion> voids;
  std::vector<FeatureDepth> feature_depths;
  // An embankment or a cutting across the road (topography.h): its slopes' feet and tops are
  // node planes, a cutting's depth an interface; the surface faces follow the shaped ground.
  Topography topography;
  // Dipping interfaces: their node planes tilted onto them, the nodes between an interface and
  // the next node plane that stays (the surface, a horizontal interface, the bottom) moved
  // along z in proportion, as many planes between as the thickest part needs; planes that come
  // within a quarter of their distance at x = y = 0 are refused.
  std::vector<DippingPlane> dipping;
  // The absorbing layer's thickness [m] (0: none): dipping planes level off in it, the ground
  // extruded through it along its normal, and no node moves below its top (a node plane then).
  double absorbing_layer = 0;
};

// Where dipping interfaces level off (x0, x1, y0, y1: the box inside the absorbing layer, on
// the coarsest cells' lines): the site's material follows the same planes.
std::array<double, 4> box_level_off(const BoxSpec& spec);

// Throws std::invalid_argument for sizes that are not positive, or two feature planes that
// would take one node plane (closer than about an element size). Refined cells keep off the
// last layer of cells above the first coarsening depth (2 : 1 between neighbours).
HexMesh make_box_mesh(const BoxSpec& spec);
// How many hexahedra it would have (cheap: for estimates before building).
long box_element_count(const BoxSpec& spec);
// Its thinnest cell's thinnest side [m] (the features' planes and thin layers make it thinner
// than the element size; refined cells are half their parent): what sets the stable step.
double box_thinnest_cell(const BoxSpec& spec);

}  // namespace soil
