#pragma once
// The hardpack command-line tool: one function per sub-command. Exit status: 0 success, 1 run-time
// failure, 2 bad input (usage, invalid scene or packing), 130 interrupted (output still written).
#include <string>
#include <vector>

namespace hardpack::cli {

using Arguments = std::vector<std::string>;

// The value following the option at args[k] (k advances to it); a missing value is bad input.
const std::string& option_value(const Arguments& args, std::size_t& k, const char* option);

int generate(const Arguments& args);
int bench(const Arguments& args);
int bench_enumeration(const Arguments& args);
int bench_accuracy(const Arguments& args);
int bench_certify(const Arguments& args);
int enumerate(const Arguments& args);
int merge(const Arguments& args);
int convert(const Arguments& args);
int render(const Arguments& args);
int analyze(const Arguments& args);
int certify(const Arguments& args);

}  // namespace hardpack::cli
