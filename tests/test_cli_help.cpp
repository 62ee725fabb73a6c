// `hardpack COMMAND --help`, `hardpack help` and `hardpack --version` as users run them, and the
// option parser's refusals. Every option a command's --help documents is accepted by that command
// (it is followed by an unknown option, which must be the one refused); the options of the usage text
// before the common parser are all still documented; the defaults --help shows are the library's;
// the version is CMake's project() version and the revision a commit of this repository; numbers are
// parsed strictly ("2x", "1e400", "abc" exit 2 naming the option); an option that does not apply to
// the input (convert --box for a LAMMPS dump, analyze --rdf-bins without the radial section) is
// refused. Every run is under `timeout`.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "certify/jamming_certificate.hpp"
#include "enumeration/enumeration_document.hpp"
#include "interop/format_dispatch.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using hardpack::testing::TemporaryDirectory;

using hardpack::testing::read_text;

namespace {

struct Outcome {
  int status = -1;
  std::string output, errors;
};

Outcome run(const TemporaryDirectory& dir, const std::vector<std::string>& args, const std::string& program = HARDPACK_CLI) {
  std::string command = "timeout 60 '" + program + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " > '" + (dir / "stdout.txt").string() + "' 2> '" + (dir / "stderr.txt").string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(dir / "stdout.txt"), read_text(dir / "stderr.txt")};
}

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The commands and, for each, the options of the usage text before the common parser.
const std::map<std::string, std::vector<std::string>> earlier_options = {
    {"generate", {"-o", "--quiet", "--resume", "--certify", "--no-certify"}},
    {"enumerate", {"--trials", "-o", "--csv", "--threads", "--shard", "--tolerance", "--plots"}},
    {"merge", {"-o", "--csv", "--plots"}},
    {"convert", {"--from", "--to", "--box", "--wrap", "--overlap-tolerance", "--density", "--xyzd-diameters"}},
    {"render", {"-o", "--from", "--view", "--contact-tolerance", "--max-panels"}},
    {"analyze", {"-o", "--csv", "--plots", "--only", "--per-particle", "--gap-tolerance", "--nearest", "--degrees",
                 "--size-classes", "--rdf-range", "--rdf-bins", "--k-gamma-minimum", "--free-volume-directions",
                 "--free-volume-seed", "--triclinic-corners", "--triclinic-tolerance", "--quiet"}},
    {"certify", {"-o", "--forces", "--contact-tolerance", "--displacement-bound", "--force-tolerance", "--objectives",
                 "--linear-programs", "--quiet"}},
    {"bench engine", {"--quick", "--large"}},
    {"bench enumeration", {"--quick"}},
    {"bench accuracy", {"--quick", "-o", "--plots", "--threads"}},
    {"bench certify", {"--quick", "--packing"}},
    {"bench finish", {"--quick", "--large"}},
    {"bench soft", {"--quick", "--large"}},
};

// One documented option: its names ("-o", "--output"), the placeholder of its value ("" for a flag)
// and its help text with the default.
struct Documented {
  std::vector<std::string> names;
  std::string value, help;
};

// The "options:" section of a --help text. A line "  -o, --output FILE   help..." (the help may start
// on the next line, indented, and continue on further ones).
std::vector<Documented> documented_options(const std::string& help) {
  std::vector<Documented> options;
  std::istringstream in(help);
  bool in_options = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "options:") {
      in_options = true;
      continue;
    }
    if (!in_options || line.empty()) continue;
    if (line.rfind("  -", 0) != 0) {  // help continued
      REQUIRE(!options.empty());
      options.back().help += " " + line;
      continue;
    }
    const std::size_t gap = line.find("  ", 2);
    const std::string spec = line.substr(2, gap == std::string::npos ? std::string::npos : gap - 2);
    Documented option;
    for (std::string word : words_of(spec)) {
      if (word.back() == ',') word.pop_back();
      if (word[0] == '-') option.names.push_back(word);
      else option.value = word;
    }
    if (gap != std::string::npos) option.help = line.substr(gap);
    options.push_back(option);
  }
  return options;
}

// The default a help text shows, "" if none.
std::string default_of(const Documented& option) {
  const std::size_t at = option.help.find("(default: ");
  if (at == std::string::npos) return "";
  const std::size_t start = at + 10;
  return option.help.substr(start, option.help.find(')', start) - start);
}

// A value the option takes: its default when that is a number, the first of a choice, else one that
// fits its placeholder.
std::string valid_value(const Documented& option) {
  const std::vector<std::string> shown = words_of(default_of(option));
  if (!shown.empty()) {
    char* end = nullptr;
    std::strtod(shown[0].c_str(), &end);
    if (*end == '\0' && option.value != "i/n") return shown[0];
  }
  if (option.value.find('|') != std::string::npos) return option.value.substr(0, option.value.find('|'));
  const std::map<std::string, std::string> by_placeholder = {
      {"K", "3"},      {"T", "1"},     {"X", "0.5"},       {"i/n", "0/2"},        {"L1,L2[,L3]", "2,2"},
      {"RHO", "1"},    {"RAD", "0.1"}, {"L,...", "4,6,8"}, {"SECTION,...", "order"}, {"FMT", "json"},
      {"B", "100"},    {"M", "8"},     {"S", "3"},         {"CONTAINER", "sphere,1"}};
  const auto known = by_placeholder.find(option.value);
  return known != by_placeholder.end() ? known->second : "some-file.json";
}

}  // namespace

TEST_CASE("every command's --help lists its options with their defaults, and the command accepts each of them") {
  const TemporaryDirectory dir("hardpack-cli-help");
  for (const auto& [command, earlier] : earlier_options) {
    CAPTURE(command);
    std::vector<std::string> help_args = words_of(command);
    help_args.push_back("--help");
    const Outcome help = run(dir, help_args);
    REQUIRE(help.status == 0);
    CHECK(help.output.rfind("usage: hardpack " + command, 0) == 0);
    CHECK(help.errors.empty());
    std::vector<std::string> short_args = words_of(command);
    short_args.push_back("-h");
    CHECK(run(dir, short_args).output == help.output);

    const std::vector<Documented> options = documented_options(help.output);
    std::vector<std::string> names;
    for (const Documented& option : options) names.insert(names.end(), option.names.begin(), option.names.end());
    for (const std::string& name : earlier) {
      CAPTURE(name);
      CHECK(std::find(names.begin(), names.end(), name) != names.end());
    }
    for (const Documented& option : options) {
      if (option.names.back() == "--help") continue;
      for (const std::string& name : option.names) {
        CAPTURE(name);
        std::vector<std::string> args = words_of(command);
        args.push_back(name);
        if (!option.value.empty()) args.push_back(valid_value(option));
        args.push_back("--no-such-option");
        const Outcome outcome = run(dir, args);
        CAPTURE(outcome.errors);
        CHECK(outcome.status == 2);
        CHECK(outcome.errors.find("unknown option --no-such-option") != std::string::npos);
        CHECK(outcome.errors.find("unknown option " + name + " ") == std::string::npos);
      }
    }
  }
}

TEST_CASE("the defaults --help shows are those the library uses") {
  const TemporaryDirectory dir("hardpack-cli-defaults");
  const auto shown_default = [&](const std::string& command, const std::string& name) {
    std::vector<std::string> args = words_of(command);
    args.push_back("--help");
    for (const Documented& option : documented_options(run(dir, args).output))
      if (std::find(option.names.begin(), option.names.end(), name) != option.names.end()) return default_of(option);
    FAIL("no option " << name << " in hardpack " << command << " --help");
    return std::string();
  };
  const hardpack::JammingCertificateOptions certificate;
  CHECK(std::stod(shown_default("certify", "--displacement-bound")) == certificate.collective.displacement_bound);
  CHECK(std::stod(shown_default("certify", "--force-tolerance")) == certificate.force_tolerance);
  CHECK(std::stoi(shown_default("certify", "--objectives")) == certificate.collective.objectives);
  CHECK(std::stod(shown_default("convert", "--density")) == hardpack::WriteOptions{}.lammps_density);
  hardpack::Scene mc;
  mc.protocol = hardpack::Scene::ProtocolKind::mc;
  const std::vector<std::string> tolerance = words_of(shown_default("enumerate", "--tolerance"));
  REQUIRE(tolerance.size() >= 5);
  CHECK(std::stod(tolerance[0]) == hardpack::default_enumeration_tolerance(hardpack::Scene{}));
  CHECK(std::stod(tolerance[3]) == hardpack::default_enumeration_tolerance(mc));
}

TEST_CASE("hardpack help lists every command with a line; no command or an unknown one is bad input") {
  const TemporaryDirectory dir("hardpack-cli-overview");
  const Outcome help = run(dir, {"help"});
  REQUIRE(help.status == 0);
  CHECK(run(dir, {"--help"}).output == help.output);
  for (const auto& [command, options] : earlier_options) {
    CAPTURE(command);
    const std::regex line("\n  " + command + " +[a-z]");
    CHECK(std::regex_search(help.output, line));
    // help COMMAND is COMMAND --help.
    std::vector<std::string> args = words_of(command);
    args.insert(args.begin(), "help");
    std::vector<std::string> direct = words_of(command);
    direct.push_back("--help");
    CHECK(run(dir, args).output == run(dir, direct).output);
  }
  const Outcome none = run(dir, {});
  CHECK(none.status == 2);
  CHECK(none.errors.find("usage: hardpack COMMAND") != std::string::npos);
  const Outcome unknown = run(dir, {"generat"});
  CHECK(unknown.status == 2);
  CHECK(unknown.errors.find("'generat'") != std::string::npos);
  const Outcome bench = run(dir, {"bench", "engin"});
  CHECK(bench.status == 2);
  CHECK(bench.errors.find("engin") != std::string::npos);
  CHECK(bench.errors.find("bench certify") != std::string::npos);
}

// The revision is written at build time, so it is the work tree's HEAD (with "+changes" when the
// build had uncommitted changes), not a stale one from the last configure.
TEST_CASE("hardpack --version: CMake's project() version and the commit this build was made from") {
  const TemporaryDirectory dir("hardpack-cli-version");
  const std::string cmake = read_text(fs::path(HARDPACK_SOURCE_DIR) / "CMakeLists.txt");
  std::smatch project;
  REQUIRE(std::regex_search(cmake, project, std::regex(R"(project\(hardpack VERSION ([0-9.]+))")));
  const Outcome version = run(dir, {"--version"});
  REQUIRE(version.status == 0);
  std::smatch printed;
  REQUIRE(std::regex_match(version.output, printed, std::regex(R"(hardpack ([0-9.]+) \(git ([0-9a-f]{12})(\+changes)?\)\n)")));
  CHECK(printed[1] == project[1]);
  const std::string commit = printed[2];
  const std::string check = "git -C '" HARDPACK_SOURCE_DIR "' cat-file -e " + commit + "^{commit} 2>/dev/null";
  CHECK_MESSAGE(std::system(check.c_str()) == 0, commit << " is not a commit of " << HARDPACK_SOURCE_DIR);
  const fs::path head = dir / "head.txt";
  REQUIRE(std::system(("git -C '" HARDPACK_SOURCE_DIR "' rev-parse --short=12 HEAD > '" + head.string() + "'").c_str()) == 0);
  CHECK_MESSAGE(read_text(head) == commit + "\n", "built from " << commit << ", HEAD is " << read_text(head)
                                                                  << " (rebuild after committing)");
}

TEST_CASE("bad option values, repeats, conflicts and options that do not apply: exit 2 naming the option") {
  const TemporaryDirectory dir("hardpack-cli-refusals");
  struct Case {
    std::vector<std::string> args;
    std::string named;
  };
  const std::vector<Case> cases = {
      {{"enumerate", "scene.json", "--trials", "4", "--threads", "2x"}, "--threads"},
      {{"enumerate", "scene.json", "--trials", "1e400"}, "--trials"},
      {{"enumerate", "scene.json", "--trials", "abc"}, "--trials"},
      {{"enumerate", "scene.json", "--trials", "4", "--tolerance", "3x"}, "--tolerance"},
      {{"bench", "accuracy", "--threads", "2x"}, "--threads"},
      {{"convert", "a.json", "b.json", "--overlap-tolerance", "1e400"}, "--overlap-tolerance"},
      {{"convert", "a.json", "b.data", "--box", "2,abc"}, "--box"},
      {{"certify", "p.json", "--force-tolerance", "nan"}, "--force-tolerance"},
      {{"certify", "p.json", "--objectives", "2.5"}, "--objectives"},
      {{"render", "p.json", "-o", "p.png", "--max-panels", "1e3"}, "--max-panels"},
      {{"analyze", "p.json", "--rdf-bins", "100.5"}, "--rdf-bins"},
      {{"enumerate", "scene.json", "--trials", "3", "--trials", "4"}, "--trials: given twice"},
      {{"generate", "scene.json", "-o", "p.json", "-o", "q.json"}, "--output: given twice"},
      {{"generate", "scene.json", "-o", "p.json", "--certify", "--no-certify"}, "--no-certify: cannot be given with --certify"},
      {{"generate", "scene.json", "-o"}, "--output: needs a value"},
      {{"generate", "scene.json", "-o", "--quiet"}, "--output: needs a value"},
      {{"generate", "scene.json", "--quiet=yes", "-o", "p.json"}, "--quiet: takes no value"},
      {{"generate", "scene.json"}, "-o PACKING.json is required"},
      {{"convert", "a.json"}, "OUT is required"},
      {{"certify", "p.json", "q.json"}, "unexpected argument q.json"},
      {{"analyze", "p.json", "--only", "contacts", "--rdf-bins", "100"}, "--rdf-bins: does not apply"},
      {{"analyze", "p.json", "--only", "radial", "--triclinic-corners", "all"}, "--triclinic-corners: does not apply"},
      {{"convert", "a.json", "b.json", "--wrap"}, "--wrap: does not apply to json input"},
      {{"convert", "a.xyz", "b.json", "--box", "2,2,2"}, "--box: does not apply to extxyz input"},
      {{"convert", "a.csv", "b.json", "--xyzd-diameters", "stored"}, "--xyzd-diameters: does not apply to csv input"},
      {{"convert", "a.json", "b.xyz", "--density", "2"}, "--density: does not apply to extxyz output"},
  };
  for (const Case& c : cases) {
    const Outcome outcome = run(dir, c.args);
    CAPTURE(c.args[0]);
    CAPTURE(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(outcome.errors.find(c.named) != std::string::npos);
    CHECK(outcome.output.empty());
  }
  // Where they apply, they are taken: the run gets as far as reading the (absent) input.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"convert", (dir / "a.csv").string(), "b.data", "--box", "2,2", "--wrap", "--density", "2"},
           {"convert", (dir / "a.xyzd").string(), "b.json", "--box", "2,2,2", "--xyzd-diameters", "contact"},
           {"convert", (dir / "a.dump").string(), "b.json", "--wrap"}}) {
    const Outcome outcome = run(dir, args);
    CAPTURE(outcome.errors);
    CHECK(outcome.status != 0);
    CHECK(outcome.errors.find("does not apply") == std::string::npos);
    CHECK(outcome.errors.find(args[1]) != std::string::npos);
  }
  // "--name=value" is the same as "--name value"; after "--" a word that starts with '-' is an argument.
  const Outcome equals = run(dir, {"enumerate", "scene.json", "--trials=4", "--threads=2x"});
  CHECK(equals.status == 2);
  CHECK(equals.errors.find("--threads: must be an integer in [1, 1024], got '2x'") != std::string::npos);
  const Outcome dashed = run(dir, {"certify", "--", "-p.json"});
  CHECK(dashed.status == 2);
  CHECK(dashed.errors.find("-p.json: cannot be read") != std::string::npos);
}
