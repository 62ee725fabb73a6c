#include "certify/sparse_lp.hpp"

#include <ClpEventHandler.hpp>
#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include "core/interrupt.hpp"

namespace hardpack {

namespace {

// Ends a solve at the next iteration (or factorisation) once an interrupt is requested: CLP then
// returns with status 5, "stopped by event". A program at N = 1e4 runs for minutes between the
// callers' own polls.
class InterruptEvents : public ClpEventHandler {
 public:
  int event(Event) override { return interrupt_requested() ? 0 : -1; }
  ClpEventHandler* clone() const override { return new InterruptEvents(*this); }
};

}  // namespace

int SparseLp::add_column(double lower, double upper, double cost) {
  column_lower.push_back(lower);
  column_upper.push_back(upper);
  objective.push_back(cost);
  return static_cast<int>(objective.size()) - 1;
}

int SparseLp::add_row(double lower, double upper) {
  row_lower.push_back(lower);
  row_upper.push_back(upper);
  return static_cast<int>(row_lower.size()) - 1;
}

void SparseLp::add_entry(int row, int column, double value) {
  rows.push_back(row);
  columns.push_back(column);
  values.push_back(value);
}

std::unique_ptr<ClpSimplex> make_clp_model(const SparseLp& lp) {
  CoinPackedMatrix matrix(true, lp.rows.data(), lp.columns.data(), lp.values.data(),
                          static_cast<CoinBigIndex>(lp.values.size()));
  // The triplet constructor sizes the matrix by its largest indices: empty trailing rows or columns
  // would be lost without this.
  matrix.setDimensions(static_cast<int>(lp.row_lower.size()), static_cast<int>(lp.objective.size()));
  auto model = std::make_unique<ClpSimplex>();
  model->setLogLevel(0);
  model->loadProblem(matrix, lp.column_lower.data(), lp.column_upper.data(), lp.objective.data(),
                     lp.row_lower.data(), lp.row_upper.data());
  model->setPrimalTolerance(lp_tolerance);
  model->setDualTolerance(lp_tolerance);
  const InterruptEvents events;
  model->passInEventHandler(&events);  // copied by the model
  return model;
}

}  // namespace hardpack
