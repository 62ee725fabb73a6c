// hardpack: generate and analyse jammed packings of hard disks and spheres.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "commands.hpp"
#include "core/interrupt.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

const std::string& option_value(const Arguments& args, std::size_t& k, const char* option) {
  if (k + 1 >= args.size()) throw ValidationError(std::string(option) + ": needs a value");
  return args[++k];
}

}  // namespace hardpack::cli

namespace {

constexpr const char* usage = R"(usage: hardpack COMMAND [ARGS]

commands:
  generate SCENE.json -o PACKING.json [--quiet] [--resume CHECKPOINT.json] [--certify | --no-certify]
                       make a jammed packing (Lubachevsky–Stillinger or Monte Carlo growth); metrics carry
                       the jamming certificate (by default up to N = 2000)
  enumerate SCENE.json --trials K [-o RESULT.json] [--csv FILE] [--threads T] [--shard i/n] [--tolerance X] [--plots DIR]
            [--resume RESULT.json]
                       distinct mechanically stable packings of a small system (3 to 64 particles);
                       under mpirun -np P the ranks share the trials and rank 0 writes the result;
                       --resume: run only the trials that RESULT.json (say, an interrupted run's) lacks;
                       --plots: frequency against rank, q2 against phi (PNG, needs python3-matplotlib)
  merge SHARD.json ... -o RESULT.json [--csv FILE] [--plots DIR]
                       combine the shard results of one enumeration
  convert IN OUT [--from FMT] [--to FMT] [--box L1,L2[,L3]] [--wrap] [--overlap-tolerance X]
                 [--density RHO] [--xyzd-diameters porosity|contact|stored]
                       a packing between formats: json, lammps-data, lammps-dump, extxyz, csv, text, xyzd
  render PACKING -o PICTURE.png [--from FMT] [--view projection|slice|both] [--contact-tolerance X] [--max-panels K]
                       draw a packing (2D disks with contacts and rattlers; 3D projection and slice) or
                       an enumeration result's distinct packings as a contact sheet (needs python3-matplotlib)
  analyze PACKING.json [-o ANALYSIS.json] [--csv DIR] [--plots DIR] [--only contacts,fabric,radial,order,voronoi,triclinic,eos,certify]
                       [--per-particle] [--gap-tolerance X] [--nearest K] [--degrees 4,6] [--size-classes K]
                       [--rdf-range X] [--rdf-bins B] [--k-gamma-minimum cell|sample|W] [--free-volume-directions M]
                       [--free-volume-seed S] [--triclinic-corners all|contacts] [--triclinic-tolerance RAD] [--quiet]
                       structure of a packing: contacts and rattlers, P(z), C(r), fabric, g(r) and Z(r), bond order
                       (contacts, k nearest, Voronoi), Voronoi cells (k-Gamma, orientational free volume), triclinic
                       cells, Song–Wang–Makse, the jamming certificate (N <= 1e4 unless asked for; above
                       N = 2000 by linear algebra alone, which may leave it undecided);
                       JSON (stdout without -o), CSV, PNG plots
  certify PACKING.json [-o CERTIFICATE.json] [--forces FILE.csv] [--contact-tolerance X]
                       [--displacement-bound X] [--force-tolerance X] [--objectives K] [--linear-programs] [--quiet]
                       is it jammed? contact forces, collective jamming (a rigidity proof or floppy motions,
                       else the linear program of Donev et al.), verdict; JSON (stdout without -o);
                       --linear-programs: skip the linear algebra and solve the programs
  bench engine [--quick] [--large]
                       event-engine speed table (collisions/s, queues, memory, jamming time)
  bench enumeration [--quick]
                       enumeration accuracy and speed on 6 bidisperse disks (MC against N_I, LS against
                       the stop pressure, trials/s against the targets)
  bench accuracy [--quick] [-o FILE] [--plots DIR] [--threads T]
                       what accuracy costs in time: LS stop pressure and growth rate, MC iterations, event
                       queue, Voronoi kernel, contact tolerance (Markdown; JSON report; PNG plots)
  bench certify [--quick] [--packing FILE ...]
                       the jamming certificate's cost, linear algebra first against the linear programs alone
  help                 this text

SIGINT or SIGTERM: generate writes the packing so far marked "interrupted" (and an LS checkpoint for
--resume), enumerate the finished trials marked "interrupted" (continue with --resume); analyze and
certify write nothing. Exit status 130; a second signal stops at once, writing nothing.
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "--help") == 0) {
    std::fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const hardpack::cli::Arguments args(argv + 2, argv + argc);
  // generate and enumerate poll the interrupt and write what they have; analyze and certify have
  // nothing to write until they end, so a signal ends them at once. The other commands keep the
  // default action (killed at once; every write is atomic).
  for (const char* handled : {"generate", "enumerate", "analyze", "certify"})
    if (command == handled) hardpack::install_interrupt_handlers();
  if (command == "analyze" || command == "certify")
    hardpack::exit_at_once_on_interrupt("hardpack " + command + ": interrupted; nothing written");
  try {
    if (command == "generate") return hardpack::cli::generate(args);
    if (command == "bench") return hardpack::cli::bench(args);
    if (command == "enumerate") return hardpack::cli::enumerate(args);
    if (command == "merge") return hardpack::cli::merge(args);
    if (command == "convert") return hardpack::cli::convert(args);
    if (command == "render") return hardpack::cli::render(args);
    if (command == "analyze") return hardpack::cli::analyze(args);
    if (command == "certify") return hardpack::cli::certify(args);
    std::fprintf(stderr, "hardpack: unknown command '%s'\n%s", command.c_str(), usage);
    return 2;
  } catch (const hardpack::ValidationError& e) {
    std::fprintf(stderr, "hardpack %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hardpack %s: %s\n", command.c_str(), e.what());
    return 1;
  }
}
