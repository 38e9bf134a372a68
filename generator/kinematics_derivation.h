#pragma once
// Symbolic kinematics of every body's G frame and every named point, in the ground frame:
// orientation R, position p, velocity v, acceleration a, angular velocity w and its rate wd,
// and the partial contributions d = dv/dqd_j and th = dw/dqd_j (the seed's Eqs. 2-3).
//
// The chain of elementary transforms is walked frame by frame. A displacement r adds
// R r to p and its rates (w x R r, ...); a rotation about a local axis u adds u * rate to w.
// So w and wd come from axes times rates, never from Rdot R^T, and no trigonometric
// simplification is needed. Consecutive rotations about the same axis, also across bodies,
// are merged into one angle, so relative angles such as Trotz(q2 - q1) cost nothing.
#include "program.h"
#include "symbolic_model.h"

namespace mbsgen {

struct DerivedModel {
  Program kinematics;       // evaluate(q, qd, qdd, t, param) -> Kinematics
  Program mass_properties;  // mass_properties(param) -> mass and inertia at G per body
  Program element_values;   // element_values(param) -> force elements', tyres' values
};

DerivedModel derive_model(const SymbolicModel& model);

// A transform chain written back as text, for comments.
std::string chain_text(const std::vector<Transform>& chain);

}  // namespace mbsgen
