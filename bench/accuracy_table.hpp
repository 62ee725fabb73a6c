#pragma once
// The accuracy benchmark's tables: rows of JSON values (numbers, strings, or statistics over seeds),
// written as they are into the report and as Markdown, with the columns each table chooses, to stdout.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hardpack::bench {

// Mean and standard error (sample standard deviation / sqrt(n)) over the seeds' values, in JSON as
// {"mean", "standard_error", "values"}; NaN (null in JSON) where undefined: the standard error of one
// value, or a mean with a non-finite value among its inputs.
nlohmann::json statistic(const std::vector<double>& values);

// statistic() of value(run) over runs.
template <class Run, class Value>
nlohmann::json statistic_over(const std::vector<Run>& runs, Value value) {
  std::vector<double> values;
  for (const Run& run : runs) values.push_back(static_cast<double>(value(run)));
  return statistic(values);
}

struct Column {
  std::string key;     // member of the row
  std::string header;  // Markdown header
  std::string format;  // printf format of a number (a statistic: its mean and its standard error)
};

struct SweepTable {
  std::string name;   // member of the report's "sweeps"
  std::string title;  // Markdown heading
  std::string note;   // printed under the table: settings, what was left out and why
  std::vector<Column> columns;
  nlohmann::json rows = nlohmann::json::array();
  // What tools/plot_accuracy.py draws: {"x": key, "y": key, "series": key, "label": key, "xlabel", "ylabel"},
  // or null for no plot.
  nlohmann::json plot;
};

nlohmann::json table_to_json(const SweepTable& table);

std::string markdown(const SweepTable& table);

}  // namespace hardpack::bench
