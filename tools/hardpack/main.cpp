// hardpack: generate and analyse jammed packings of hard disks and spheres.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "core/build_revision.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "core/interrupt.hpp"
#include "interop/text_lines.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      {"generate", "make a jammed packing (Lubachevsky–Stillinger, Monte Carlo growth or soft spheres) from a scene", generate},
      {"enumerate", "the distinct mechanically stable packings of a small system (3 to 64 particles), with their frequencies",
       enumerate},
      {"merge", "combine the shard results of one enumeration", merge},
      {"convert", "a packing between formats: json, lammps-data, lammps-dump, extxyz, csv, text, xyzd", convert},
      {"render", "draw a packing, or an enumeration result's distinct packings as a contact sheet (PNG, PDF, SVG)", render},
      {"analyze", "structure of a packing: contacts, fabric, g(r), bond order, Voronoi and triclinic cells, equation of "
                  "state, the jamming certificate",
       analyze},
      {"certify", "is it jammed? contact forces, collective jamming and a verdict", certify},
      {"bench engine", "event-engine speed table (collisions/s, queues, memory, jamming time)", bench_engine},
      {"bench enumeration", "enumeration accuracy and speed on 6 bidisperse disks", bench_enumeration},
      {"bench accuracy", "what accuracy costs in time: the LS, MC, queue, Voronoi and contact-tolerance sweeps",
       bench_accuracy},
      {"bench certify", "the jamming certificate's cost, linear algebra first against the linear programs alone",
       bench_certify},
      {"bench finish", "the linear-programming finish's cost beside the compression's, and the certificate's",
       bench_finish},
      {"bench soft", "soft-sphere FIRE beside LAMMPS's on the same start, and the jamming onset's cost", bench_soft},
      {"bench deposition", "N = 1e4 spheres poured with e = 0.5 until settled: CPU s, collisions, beside periodic NVE",
       bench_deposition},
      {"bench shapes", "MC packings of ellipses, spherocylinders and dimers: phi and <z> against the aspect ratio",
       bench_shapes},
  };
  return commands;
}

}  // namespace hardpack::cli

namespace {

using hardpack::cli::Command;

// The commands whose name starts with `prefix`, one line each.
std::string command_list(const std::string& prefix) {
  std::string text;
  for (const Command& c : hardpack::cli::all_commands()) {
    const std::string name = c.name;
    if (name.rfind(prefix, 0) != 0) continue;
    text += hardpack::cli::help_line(name, c.summary);
  }
  return text;
}

std::string overview() {
  return "usage: hardpack COMMAND [ARGS]\n\ncommands:\n" + command_list("") +
         hardpack::cli::help_line("help [COMMAND]", "this list, or the command's help") +
         hardpack::cli::help_line("--version", "the version and git revision") + "\n"
         "hardpack COMMAND --help: the command's arguments and options, with their defaults.\n\n"
         "SIGINT or SIGTERM: generate writes the packing so far marked \"interrupted\" (and an LS checkpoint for\n"
         "--resume), enumerate the finished trials marked \"interrupted\" (continue with --resume); analyze and\n"
         "certify write nothing. Exit status 130; a second signal stops at once, writing nothing.\n";
}

// The command that the first `length` words name ("generate", or "bench" "engine"); null if none.
const Command* command_named(const hardpack::cli::Arguments& words, std::size_t& length) {
  for (const Command& c : hardpack::cli::all_commands()) {
    const std::vector<std::string_view> name = hardpack::split_fields(c.name, " ");
    if (words.size() >= name.size() && std::equal(name.begin(), name.end(), words.begin())) {
      length = name.size();
      return &c;
    }
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  hardpack::cli::Arguments words(argv + 1, argv + argc);
  if (words.empty()) {
    std::fputs(overview().c_str(), stderr);
    return 2;
  }
  if (words[0] == "--version") {
    std::printf("hardpack %s (git %s)\n", HARDPACK_VERSION, hardpack::build_git_revision());
    return 0;
  }
  if (words[0] == "help" || words[0] == "--help" || words[0] == "-h") {
    if (words.size() == 1) {
      std::fputs(overview().c_str(), stdout);
      return 0;
    }
    words.erase(words.begin());  // help COMMAND: that command's --help
    words.push_back("--help");
  }
  std::size_t length = 1;
  const Command* command = command_named(words, length);
  if (!command) {
    // A group ("bench") without its sub-command lists its sub-commands.
    const std::string group = command_list(words[0] + " ");
    const bool help = words.size() > 1 && (words[1] == "--help" || words[1] == "-h");
    if (!group.empty() && help) {
      std::printf("usage: hardpack %s COMMAND [ARGS]\n\ncommands:\n%s", words[0].c_str(), group.c_str());
      return 0;
    }
    if (!group.empty())
      std::fprintf(stderr, "hardpack %s: expected one of these commands%s%s:\n%s", words[0].c_str(),
                   words.size() > 1 ? ", got " : "", words.size() > 1 ? words[1].c_str() : "", group.c_str());
    else
      std::fprintf(stderr, "hardpack: unknown command '%s'\n%s", words[0].c_str(), overview().c_str());
    return 2;
  }
  const hardpack::cli::Arguments args(words.begin() + static_cast<std::ptrdiff_t>(length), words.end());
  // generate and enumerate poll the interrupt and write what they have; analyze and certify have
  // nothing to write until they end, so a signal ends them at once. The other commands keep the
  // default action (killed at once; every write is atomic).
  const std::string name = command->name;
  for (const char* handled : {"generate", "enumerate", "analyze", "certify"})
    if (name == handled) hardpack::install_interrupt_handlers();
  if (name == "analyze" || name == "certify")
    hardpack::exit_at_once_on_interrupt("hardpack " + name + ": interrupted; nothing written");
  try {
    return command->run(args);
  } catch (const hardpack::cli::HelpShown&) {
    return 0;
  } catch (const hardpack::ValidationError& e) {
    std::fprintf(stderr, "hardpack %s: %s\n", command->name, e.what());
    return 2;
  } catch (const nlohmann::json::exception& e) {  // a member of an input document of the wrong type
    std::fprintf(stderr, "hardpack %s: %s\n", command->name, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hardpack %s: %s\n", command->name, e.what());
    return 1;
  }
}
