// The CLI's inputs and outputs as users meet them, the binary in a child process: an output that is
// an input, that cannot be written, or that another run is writing is refused before the run (exit 2,
// the system's reason); a write that fails late keeps the result and says where (exit 1); killed runs'
// temporary files are cleaned; every JSON reader refuses deep nesting, numbers beyond a double and
// duplicate keys, naming the file and the key (exit 2); a missing input is exit 2 for every command;
// N = 1e9 is refused up front with the memory it needs; "no backbone" instead of "nan".
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/matplotlib.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

namespace {

using hardpack::testing::read_text;
using hardpack::testing::TemporaryDirectory;
using hardpack::testing::write_text;



struct Outcome {
  int status = -1;  // exit status; -1: killed by a signal or by the timeout
  std::string errors;
};

// A CLI process started in the background, stdout discarded, stderr to a file in `dir`, with
// TMPDIR set to dir/keep (where results that could not be written are kept).
class Cli {
 public:
  Cli(const TemporaryDirectory& dir, const std::vector<std::string>& args, const std::string& name = "stderr")
      : errors_(dir / (name + ".txt")) {
    fs::create_directories(dir / "keep");
    const std::string keep = (dir / "keep").string();
    std::vector<std::string> words{HARDPACK_CLI};
    words.insert(words.end(), args.begin(), args.end());
    pid_ = ::fork();
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      ::setenv("TMPDIR", keep.c_str(), 1);
      const int err = ::open(errors_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), out = ::open("/dev/null", O_WRONLY);
      ::dup2(err, STDERR_FILENO);
      ::dup2(out, STDOUT_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }

  // Waits for the process, killing it after `timeout`.
  Outcome wait(std::chrono::seconds timeout = 300s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        FAIL_CHECK("timed out");
        return {-1, read_text(errors_)};
      }
      std::this_thread::sleep_for(10ms);
    }
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(errors_)};
  }

  pid_t pid() const { return pid_; }

 private:
  fs::path errors_;
  pid_t pid_ = -1;
};

Outcome run_cli(const TemporaryDirectory& dir, const std::vector<std::string>& args) { return Cli(dir, args).wait(); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

// Waits (up to a minute) until `path` exists: the run has claimed its output.
bool appears(const fs::path& path) {
  for (int k = 0; k < 6000 && !fs::exists(path); ++k) std::this_thread::sleep_for(10ms);
  return fs::exists(path);
}

// 2D, quick (well under a second).
const std::string small_scene = R"({"dimension": 2, "seed": 5, "particles": {"count": 40}})";
// 3D, a few seconds: long enough to act on the output while it runs.
const std::string slow_scene = R"({"dimension": 3, "seed": 2, "particles": {"count": 300}})";

// A packing file made by generate, for the commands that read one.
std::string make_packing(const TemporaryDirectory& dir) {
  write_text(dir / "small.json", small_scene);
  const std::string packing = (dir / "packing.json").string();
  const Outcome made = run_cli(dir, {"generate", (dir / "small.json").string(), "-o", packing, "--quiet"});
  REQUIRE(made.status == 0);
  return packing;
}

}  // namespace

TEST_CASE("an output that is an input is refused, and the input is untouched") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string scene = (dir / "scene.json").string(), packing = make_packing(dir);
  write_text(scene, small_scene);
  fs::create_directories(dir / "sub");
  fs::create_hard_link(packing, dir / "link.json");
  const std::string scene_text = read_text(scene), packing_text = read_text(packing);
  const std::vector<std::vector<std::string>> commands = {
      {"generate", scene, "-o", scene},
      {"generate", scene, "-o", (dir / "sub" / ".." / "scene.json").string()},
      {"generate", "--resume", packing, "-o", (dir / "link.json").string()},
      {"enumerate", scene, "--trials", "2", "--csv", scene},
      {"analyze", packing, "-o", packing},
      {"certify", packing, "--forces", (dir / "link.json").string()},
      {"convert", packing, packing},
      {"merge", packing, "-o", packing},
  };
  for (const std::vector<std::string>& command : commands) {
    INFO(joined(command));
    const Outcome refused = run_cli(dir, command);
    CAPTURE(refused.errors);
    CHECK(refused.status == 2);
    CHECK(contains(refused.errors, "is an input of this command"));
  }
  CHECK(read_text(scene) == scene_text);
  CHECK(read_text(packing) == packing_text);
  CHECK_FALSE(fs::exists(packing + ".lock"));
}

TEST_CASE("outputs that cannot be written are refused before the run, with the system's reason") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string scene = (dir / "scene.json").string(), packing = make_packing(dir);
  write_text(scene, slow_scene);
  fs::create_directories(dir / "a-directory");
  struct Case {
    std::vector<std::string> args;
    std::string reason;
  };
  const std::string missing = (dir / "missing").string(), file = scene;  // a file where a directory is needed
  const std::vector<Case> cases = {
      {{"generate", scene, "-o", missing + "/out.json"}, "cannot write into " + missing + ": No such file or directory"},
      {{"generate", scene, "-o", file + "/out.json"}, "cannot write into " + file + ": Not a directory"},
      {{"generate", scene, "-o", (dir / "a-directory").string()}, "is a directory"},
      {{"render", packing, "-o", missing + "/picture.png"}, "No such file or directory"},
      {{"analyze", packing, "--csv", file + "/tables"}, "is not a directory"},
      {{"certify", packing, "-o", missing + "/certificate.json"}, "No such file or directory"},
      {{"convert", packing, missing + "/packing.xyz"}, "No such file or directory"},
  };
  for (const Case& c : cases) {
    INFO(joined(c.args));
    const Outcome refused = run_cli(dir, c.args);
    CAPTURE(refused.errors);
    CHECK(refused.status == 2);
    CHECK(contains(refused.errors, c.reason));
    CHECK_FALSE(contains(refused.errors, "Traceback"));  // render: refused before Python runs
  }
  // Nothing ran: no result had to be kept elsewhere.
  CHECK(fs::is_empty(dir / "keep"));
  CHECK_FALSE(fs::exists(dir / "missing"));
}

TEST_CASE("a write that fails after the run keeps the result and says where (directory removed during the run)") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string scene = (dir / "scene.json").string();
  write_text(scene, slow_scene);
  fs::create_directories(dir / "gone");
  Cli run(dir, {"generate", scene, "-o", (dir / "gone" / "out.json").string(), "--quiet"});
  REQUIRE(appears(dir / "gone" / "out.json.lock"));
  fs::remove_all(dir / "gone");
  const Outcome outcome = run.wait();
  CAPTURE(outcome.errors);
  CHECK(outcome.status == 1);
  const fs::path kept = dir / "keep" / ("hardpack-kept-" + std::to_string(run.pid()) + "-out.json");
  CHECK(contains(outcome.errors, "No such file or directory"));
  CHECK(contains(outcome.errors, "the result is kept in " + kept.string()));
  REQUIRE(fs::exists(kept));
  const json document = json::parse(read_text(kept));
  CHECK(document.at("format") == "hardpack-packing");
  CHECK(document.at("particles").at("radii").size() == 300);
  CHECK(document.at("interrupted") == false);
}

TEST_CASE("render: a picture whose directory was removed while drawing is kept, and render says where") {
  if (!hardpack::testing::matplotlib_available()) {
    MESSAGE("skipped: python3 cannot import matplotlib (Debian package python3-matplotlib)");
    return;
  }
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string packing = make_packing(dir);
  fs::create_directories(dir / "gone");
  Cli run(dir, {"render", packing, "-o", (dir / "gone" / "picture.png").string()});
  REQUIRE(appears(dir / "gone" / "picture.png.lock"));
  fs::remove_all(dir / "gone");
  const Outcome outcome = run.wait();
  CAPTURE(outcome.errors);
  CHECK(outcome.status == 1);
  CHECK_FALSE(contains(outcome.errors, "Traceback"));
  const fs::path kept = dir / "keep" / ("hardpack-kept-" + std::to_string(run.pid()) + "-picture.png");
  CHECK(contains(outcome.errors, "the result is kept in " + kept.string()));
  CHECK(read_text(kept).substr(0, 8) == "\x89PNG\r\n\x1a\n");  // the PNG signature
}

TEST_CASE("a second writer of the same output is refused while the first runs; the first completes") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string scene = (dir / "scene.json").string(), output = (dir / "out.json").string();
  write_text(scene, slow_scene);
  Cli first(dir, {"generate", scene, "-o", output, "--quiet"}, "first");
  REQUIRE(appears(output + ".lock"));
  const Outcome second = run_cli(dir, {"generate", scene, "-o", output, "--quiet"});
  CAPTURE(second.errors);
  CHECK(second.status == 2);
  CHECK(contains(second.errors, "process " + std::to_string(first.pid()) + " is writing it"));
  const Outcome completed = first.wait();
  CHECK(completed.status == 0);
  CHECK(json::parse(read_text(output)).at("particles").at("radii").size() == 300);
  CHECK_FALSE(fs::exists(output + ".lock"));
}

TEST_CASE("temporary files left by a killed run are removed by the next run on that output") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string scene = (dir / "scene.json").string(), output = (dir / "out.json").string();
  write_text(scene, slow_scene);
  // A run killed while writing leaves OUT.tmp.PID; SIGKILL it as soon as it has claimed the output and
  // plant the temporary file it would have left.
  Cli killed(dir, {"generate", scene, "-o", output, "--quiet"}, "killed");
  REQUIRE(appears(output + ".lock"));
  ::kill(killed.pid(), SIGKILL);
  CHECK(killed.wait().status == -1);
  const std::string left = output + ".tmp." + std::to_string(killed.pid());
  write_text(left, "{\"half");
  write_text(dir / "small.json", small_scene);
  const Outcome next = run_cli(dir, {"generate", (dir / "small.json").string(), "-o", output, "--quiet"});
  CHECK(next.status == 0);
  CHECK_FALSE(fs::exists(left));
  CHECK_FALSE(fs::exists(output + ".lock"));  // the killed run's lock file was taken over and removed
  CHECK(json::parse(read_text(output)).at("particles").at("radii").size() == 40);
}

TEST_CASE("a missing input is exit 2, naming the file, for every command") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string absent = (dir / "absent").string();
  const std::vector<std::vector<std::string>> commands = {
      {"generate", absent + ".json", "-o", (dir / "o.json").string()},
      {"generate", "--resume", absent + ".json", "-o", (dir / "o.json").string()},
      {"enumerate", absent + ".json", "--trials", "1"},
      {"merge", absent + ".json", "-o", (dir / "o.json").string()},
      {"analyze", absent + ".json"},
      {"certify", absent + ".json"},
      {"render", absent + ".json", "-o", (dir / "o.png").string()},
      {"convert", absent + ".json", (dir / "o.xyz").string()},
      {"convert", absent + ".xyz", (dir / "o.json").string()},
      {"convert", absent + ".xyzd", (dir / "o.json").string()},
  };
  for (const std::vector<std::string>& command : commands) {
    INFO(joined(command));
    const Outcome outcome = run_cli(dir, command);
    CAPTURE(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(contains(outcome.errors, absent));
    CHECK(contains(outcome.errors, "cannot be read: No such file or directory"));
  }
}

TEST_CASE("every JSON reader refuses deep nesting, numbers beyond a double and duplicate keys, naming file and key") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string packing = make_packing(dir);
  const std::string packing_text = read_text(packing);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  struct Bad {
    std::string name, text, named;  // the message names the file and this
  };
  const std::string first_radius = R"("radii": [)";
  const std::vector<Bad> bad_packings = {
      {"deep", deep, "nested deeper than 64"},
      {"overflow", std::string(packing_text).replace(packing_text.find(first_radius), first_radius.size(), first_radius + "1e400, "),
       "particles.radii[0]: the number 1e400 is beyond the range of a double"},
      {"duplicate", "{\"dimension\": 3, " + packing_text.substr(1), "dimension: duplicate key"},
  };
  for (const Bad& bad : bad_packings) {
    const std::string path = (dir / ("bad-" + bad.name + ".json")).string();
    write_text(path, bad.text);
    for (const std::vector<std::string>& command : std::vector<std::vector<std::string>>{
             {"analyze", path},
             {"certify", path},
             {"convert", path, (dir / "o.xyz").string()},
             {"render", path, "-o", (dir / "o.png").string()},
             {"merge", path, "-o", (dir / "o.json").string()},
             {"generate", "--resume", path, "-o", (dir / "o.json").string()}}) {
      INFO(joined(command));
      const Outcome outcome = run_cli(dir, command);
      CAPTURE(outcome.errors);
      CHECK(outcome.status == 2);
      CHECK(contains(outcome.errors, path + ": "));
      CHECK(contains(outcome.errors, bad.named));
    }
  }
  const std::vector<Bad> bad_scenes = {
      {"deep scene", deep, "nested deeper than 64"},
      {"count 1e400", R"({"dimension": 2, "particles": {"count": 1e400}})",
       "particles.count: the number 1e400 is beyond the range of a double"},
      {"count twice", R"({"dimension": 2, "particles": {"count": 40, "count": 400}})", "particles.count: duplicate key"},
  };
  for (const Bad& bad : bad_scenes) {
    CAPTURE(bad.name);
    const std::string path = (dir / "bad-scene.json").string();
    write_text(path, bad.text);
    for (const std::vector<std::string>& command :
         std::vector<std::vector<std::string>>{{"generate", path, "-o", (dir / "o.json").string()}, {"enumerate", path, "--trials", "1"}}) {
      const Outcome outcome = run_cli(dir, command);
      CAPTURE(outcome.errors);
      CHECK(outcome.status == 2);
      CHECK(contains(outcome.errors, path + ": "));
      CHECK(contains(outcome.errors, bad.named));
    }
  }
  CHECK_FALSE(fs::exists(dir / "o.json"));
}

TEST_CASE("certify names the file of a packing it refuses") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string path = (dir / "negative.json").string();
  write_text(path, R"({"format": "hardpack-packing", "version": 1, "dimension": 2,
    "box": {"lengths": [4, 4], "periodic": [true, true]}, "particles": {"positions": [[1, 1]], "radii": [-0.5]}})");
  const Outcome outcome = run_cli(dir, {"certify", path});
  CAPTURE(outcome.errors);
  CHECK(outcome.status == 2);
  CHECK(contains(outcome.errors, path + ": particles.radii[0]: must be > 0, got -0.5"));
}

TEST_CASE("particle counts beyond the machine's memory or the engine's indices are refused up front") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  const std::string scene = (dir / "scene.json").string();
  const double physical = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  // N = 1e9 needs far more than 100 GB (the engine alone ~191 bytes per particle, the packing file more).
  if (physical < 1e11) {
    write_text(scene, R"({"dimension": 3, "particles": {"count": 1e9}})");
    const Outcome outcome = run_cli(dir, {"generate", scene, "-o", (dir / "o.json").string()});
    CAPTURE(outcome.errors);
    CHECK(outcome.status == 2);
    CHECK(contains(outcome.errors, scene + ": particles.count: 1000000000 particles need about"));
    CHECK(contains(outcome.errors, "physical memory"));
  } else {
    MESSAGE("skipped N = 1e9: this machine has " << physical << " bytes");
  }
  write_text(scene, R"({"dimension": 3, "particles": {"count": 4294967296}})");
  const Outcome outcome = run_cli(dir, {"generate", scene, "-o", (dir / "o.json").string()});
  CAPTURE(outcome.errors);
  CHECK(outcome.status == 2);
  CHECK(contains(outcome.errors, "particles.count: must be at most 4294967295"));
}

TEST_CASE("a packing without a backbone says so instead of printing nan") {
  const TemporaryDirectory dir("hardpack-cli-outputs");
  // One Monte Carlo iteration from a dilute start: no particle touches another, all are rattlers.
  write_text(dir / "mc.json", R"({"dimension": 2, "seed": 3, "particles": {"count": 20}, "protocol": {"type": "mc", "iterations": 1}})");
  const Outcome generated = run_cli(dir, {"generate", (dir / "mc.json").string(), "-o", (dir / "mc-packing.json").string()});
  CAPTURE(generated.errors);
  CHECK(generated.status == 0);
  CHECK(contains(generated.errors, "no backbone  rattlers 20"));
  CHECK_FALSE(contains(generated.errors, "nan"));
  const Outcome analyzed = run_cli(dir, {"analyze", (dir / "mc-packing.json").string(), "--only", "contacts", "-o",
                                         (dir / "analysis.json").string()});
  CHECK(analyzed.status == 0);
  CHECK(contains(analyzed.errors, "no backbone  rattlers 20"));
  CHECK_FALSE(contains(analyzed.errors, "nan"));
}
