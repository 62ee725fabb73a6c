#pragma once
// A sparse linear program in CLP (COIN-OR), built from triplets: the one place that knows CLP's
// loading API. Columns and rows carry bounds.
#include <limits>
#include <memory>
#include <vector>

class ClpSimplex;

namespace hardpack {

struct SparseLp {
  std::vector<int> rows, columns;  // triplets (row, column, value) of the constraint matrix
  std::vector<double> values;
  std::vector<double> column_lower, column_upper, objective;
  std::vector<double> row_lower, row_upper;

  // Appends a column with its bounds and objective coefficient; returns its index.
  int add_column(double lower, double upper, double cost);
  // Appends a row with its bounds; returns its index.
  int add_row(double lower, double upper);
  void add_entry(int row, int column, double value);
};

inline constexpr double lp_infinity = std::numeric_limits<double>::max();  // CLP's COIN_DBL_MAX

// Feasibility and optimality tolerances of every solve, on the scaled problems the callers build
// (unknowns of order one): CLP's defaults are 1e-7.
inline constexpr double lp_tolerance = 1e-9;

// A silent CLP model of the program, tolerances set; minimises unless told otherwise. Its solves stop
// at the next iteration once an interrupt is requested (core/interrupt.hpp), leaving the model not
// proven optimal: callers check interrupt_requested() before reading a failure into the status.
std::unique_ptr<ClpSimplex> make_clp_model(const SparseLp& lp);

}  // namespace hardpack
