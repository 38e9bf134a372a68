#pragma once
// Road profiles from text, as users write them on the command line:
//   trapezoid:height=0.054,length=1.7,ramp=0.4[,plateau=..][,ramp_up=..,ramp_down=..][,at=S]
//   halfsine:height=0.054,length=1.7[,at=S]        arc:height=..,length=..[,at=S]
//   step:height=0.02[,at=S]                        cleat:height=..,length=..[,at=S]
//   profile:file=road.csv[,at=S]                   iso8608:class=B[,seed=1][,at=S][,length=L]
//   flat
// joined with '+' to add them. `at` is where the shape starts along the road [m]. The
// bumps (trapezoid, halfsine, arc, step, cleat) take width=W[,y=Y][,side=S] to limit them
// across the road (lateral_shape.h): a speed cushion, a pothole (negative height), a manhole.
#include <memory>
#include <string>
#include <vector>

#include "road/lateral_shape.h"
#include "road/road_profile.h"

namespace bumpwave {

struct RoadSpec {
  std::shared_ptr<const RoadProfile> profile;  // the full-width part, along the track
  std::vector<LateralShape> lateral;           // the parts limited across the road
  double start = 0, end = 0;  // the stretch that is not flat; start == end for a flat road
  std::string text;
};

// Throws std::invalid_argument naming the part and field at fault. `default_start` is the
// `at` of shapes that do not give one.
RoadSpec parse_road(const std::string& text, double default_start);

}  // namespace bumpwave
