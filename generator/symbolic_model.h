#pragma once
// GiNaC symbols for a parsed model: parameters, coordinates with their rates and
// accelerations, and time; and the time-derivative operator built from them.
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model.h"

namespace mbsgen {

struct CoordinateSymbols {
  const Coordinate* source = nullptr;
  GiNaC::symbol q, qd, qdd;  // named NAME, NAME_d, NAME_dd
  int free_index = -1;       // position among free coordinates, -1 otherwise
  GiNaC::ex value;           // prescribed: q(t); locked: the constant
};

class SymbolicModel {
 public:
  explicit SymbolicModel(const Model& model);

  const Model& model() const { return model_; }
  const GiNaC::symbol& time() const { return t_; }
  const std::vector<CoordinateSymbols>& coordinates() const { return coordinates_; }
  const std::vector<GiNaC::symbol>& parameters() const { return parameters_; }
  std::vector<const CoordinateSymbols*> free_coordinates() const;

  // Parses a checked expression; locked coordinates are replaced by their values.
  GiNaC::ex parse(const ExpressionText& expression) const;

  // Total time derivative along the motion: free and prescribed coordinates move, and
  // t appears explicitly: D(e) = sum_j (de/dq_j qd_j + de/dqd_j qdd_j) + de/dt.
  GiNaC::ex time_derivative(const GiNaC::ex& e) const;

 private:
  const Model& model_;
  GiNaC::symbol t_{"t"};
  std::vector<GiNaC::symbol> parameters_;
  std::vector<CoordinateSymbols> coordinates_;
  GiNaC::symtab table_;
};

// Value of a constant expression (numbers, pi, functions), for parameter defaults.
double evaluate_constant(const ExpressionText& expression);

}  // namespace mbsgen
