#pragma once
// The ground's surface across the road where it is not flat: an embankment carrying the road
// (a trapezoid of fill on the original ground) or a cutting with the road in it (a trapezoid
// of ground taken away), the same all along the road (x). Both are meshed from the box's
// lattice of axis-aligned cells (box_mesh.h) by moving its nodes across the road only:
//  - an embankment's cells stand on the surface cells under its base, n layers of them up to
//    its height, and each node at height z moves towards the centre line by n z / b of its
//    distance from it (b the base's half-width): the base's outer faces become the slopes, the
//    top the crest, and no cell degenerates at the toes;
//  - a cutting's ground cells over the road's bottom are left out and the ground beside it, in
//    its depth C, moves away from the road by n (C - d) at its wall, less linearly to nothing
//    at `reach` from the wall: the walls become the slopes, the floor stays where it is.
// The moves are bilinear in (y, z) between node planes (the planes where they change slope
// are node planes of the surface level), so the cells' trilinear geometry holds them exactly
// and the nodes of finer cells still lie on their coarser neighbours' faces. Horizontal
// planes stay horizontal: the layers' interfaces (which follow the original ground) remain
// node planes.
namespace soil {

struct Topography {
  enum class Kind { flat, embankment, cutting };
  Kind kind = Kind::flat;
  double centre_y = 0;   // the road's centre line [m]
  double height = 0;     // an embankment's height or a cutting's depth [m]
  double top_width = 0;  // the crest's or the cutting's bottom width [m]
  double slope = 0;      // the side slopes' horizontal run per unit height (1 : n)

  bool flat() const { return kind == Kind::flat; }
  double road_half_width() const { return 0.5 * top_width; }
  // Where the slopes meet the original ground, from the centre line: an embankment's toes, a
  // cutting's top edges [m].
  double foot_half_width() const { return road_half_width() + slope * height; }
  // The surface's height above the original ground at y [m] (negative in a cutting).
  double surface(double y) const;
  // The cutting's ground moved beside it: from its wall to `reach` beyond it (3 n C: the
  // cells there narrowed by at most a third at the surface), at least `min_reach` [m].
  double cutting_reach(double min_reach) const;
  // The outermost y [m] from the centre line where the mesh moves (the zone features and the
  // absorbing layer keep clear of).
  double moved_half_width(double min_reach) const;
};

// y of a lattice node (y, z) of the flat box on the shaped ground (z unchanged). `reach` is the
// cutting's (Topography::cutting_reach), snapped by the mesh onto one of its node planes.
double shaped_y(const Topography& t, double reach, double y, double z);

}  // namespace soil
