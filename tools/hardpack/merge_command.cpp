// hardpack merge: shard results of one enumeration combined into the result of the whole run.
#include <chrono>
#include <cstdio>
#include <fstream>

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
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&](const char* name) { return option_value(args, k, name); };
    if (a == "-o" || a == "--output") output_path = value("-o");
    else if (a == "--csv") csv_path = value("--csv");
    else if (a == "--plots") plots_path = value("--plots");
    else if (!a.empty() && a[0] == '-') throw ValidationError("unknown option " + a);
    else inputs.push_back(a);
  }
  if (output_path.empty()) throw ValidationError("-o RESULT.json is required");
  if (inputs.empty()) throw ValidationError("at least one enumeration result to merge is required");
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
