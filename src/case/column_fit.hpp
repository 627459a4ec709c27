#pragma once
// The value of one numeric parameter of a case's bed or turbulence closure at which the column model
// (column/column_model.hpp) carries the case's discharge q = Q / B_w at the case's water surface: a
// calibration of the closure against the flume's measured discharge and depth.
//
// A bracketed root find of q_column(value) - q in the parameter's allowed range (the case schema's):
// the range is sampled (its finite ends, and powers of two times the case's value within it), the first
// sign change is bisected to a relative discharge error of 1e-9.
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace gs {

struct ColumnFitResult {
  std::string key;
  double value = 0.0;      // the fitted value
  double discharge = 0.0;  // what the column model carries with it, m^2/s
  double target = 0.0;     // the case's q, m^2/s
  int solves = 0;          // column solves taken
};

// Throws std::invalid_argument naming the allowed keys when `key` is not a numeric [bed] or [turbulence]
// parameter of the case, and naming the allowed range, the part of it searched and the discharges the
// column carries there when no value in it carries q. `discharge` > 0 replaces the case's q.
ColumnFitResult fit_column_parameter(const std::string& file, const std::vector<std::string>& overrides,
                                     const std::string& key, double discharge = 0.0);

}  // namespace gs
