// hardpack merge: shard results of one enumeration combined into the result of the whole run.
#include <chrono>
#include <cstdio>
#include <fstream>

#include "command_line.hpp"
#include "commands.hpp"
#include "enumeration/enumeration_document.hpp"
#include "enumeration_plots.hpp"
#include "io/atomic_file.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

int merge(const Arguments& args) {
  std::vector<std::string> inputs;
  std::string output_path, csv_path, plots_path;
  CommandLine line("merge");
  line.argument({.name = "SHARD.json", .help = "the shard results of one enumeration (enumerate --shard i/n, or separate runs of one scene)",
                 .count = Positional::Count::one_or_more,
                 .set = [&](const std::string& path) { inputs.push_back(path); }});
  line.option({.name = "--output", .alias = "-o", .value = "RESULT.json", .help = "the merged result", .required = true,
               .set = store(output_path)});
  line.option({.name = "--csv", .value = "FILE", .help = "the table of distinct packings", .set = store(csv_path)});
  line.option({.name = "--plots", .value = "DIR",
               .help = "frequency against rank, q2 against phi (PNG, needs python3-matplotlib)", .set = store(plots_path)});
  line.parse(args);
  const OutputClaim claim(inputs, {output_path, csv_path}, {plots_path});
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();

  std::vector<nlohmann::json> documents;
  for (const std::string& path : inputs) documents.push_back(load_json(path));
  nlohmann::json document = merge_enumerations(documents, inputs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  document["provenance"] = provenance("merge", wall, cpu_seconds() - cpu_start);
  document["provenance"]["inputs"] = inputs;
  save_json(output_path, document);
  if (!csv_path.empty()) write_file_atomically(csv_path, enumeration_csv(document));
  if (!plots_path.empty()) write_enumeration_plots(document, plots_path);
  return 0;
}

}  // namespace hardpack::cli
