#pragma once
// The accuracy benchmark: the sweeps of accuracy_sweeps.hpp in order, their Markdown tables on stdout
// as they finish.
#include <nlohmann/json.hpp>

#include "accuracy_sweeps.hpp"

namespace hardpack::bench {

struct AccuracyReport {
  // {"format": "hardpack-bench-accuracy", "version", "quick", "seeds", "threads", "sweeps", "checks"}:
  // what tools/plot_accuracy.py draws; the caller adds the provenance.
  nlohmann::json report;
  bool event_queues_identical = false;  // the calendar and Boost.Heap queues gave the same packings bit for bit
};

AccuracyReport run_accuracy_benchmark(const AccuracySettings& settings);

}  // namespace hardpack::bench
