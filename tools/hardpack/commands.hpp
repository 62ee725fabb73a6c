#pragma once
// The hardpack command-line tool: one function per sub-command. Exit status: 0 success, 1 run-time
// failure, 2 bad input (usage, invalid scene or packing), 130 interrupted (output still written).
#include <string>
#include <vector>

namespace hardpack::cli {

using Arguments = std::vector<std::string>;

// A sub-command: its name as typed ("generate", "bench engine"), one line saying what it does (the
// line of `hardpack help` and the head of its --help), and the function that runs it on the
// arguments after its name.
struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Arguments& args);
};

// Every sub-command, in the order `hardpack help` lists them.
const std::vector<Command>& all_commands();

int generate(const Arguments& args);
int enumerate(const Arguments& args);
int merge(const Arguments& args);
int convert(const Arguments& args);
int render(const Arguments& args);
int analyze(const Arguments& args);
int certify(const Arguments& args);
int bench_engine(const Arguments& args);
int bench_enumeration(const Arguments& args);
int bench_accuracy(const Arguments& args);
int bench_certify(const Arguments& args);
int bench_finish(const Arguments& args);
int bench_soft(const Arguments& args);
int bench_deposition(const Arguments& args);
int bench_shapes(const Arguments& args);

}  // namespace hardpack::cli
