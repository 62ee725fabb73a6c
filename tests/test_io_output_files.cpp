// The output side of lib/io: the atomic writer keeps a result it cannot write where it says, and
// removes what killed runs left; an OutputClaim refuses, before any run, outputs that are inputs,
// that cannot be written, or that another process is writing.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/validation_error.hpp"
#include "io/atomic_file.hpp"
#include "io/output_claim.hpp"
#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace fs = std::filesystem;

namespace {

using hardpack::testing::read_text;
using hardpack::testing::TemporaryDirectory;


// The PID of a process that has exited and been reaped, so no process has it (until it is reused).
pid_t finished_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

template <class F>
std::string validation_message(F&& f) {
  try {
    f();
  } catch (const hardpack::ValidationError& error) {
    return error.what();
  }
  FAIL("not refused");
  return "";
}

}  // namespace

TEST_CASE("a write that fails keeps the contents in $TMPDIR and says where") {
  const TemporaryDirectory dir("hardpack-output-files");
  const fs::path keep = dir / "keep";
  fs::create_directories(keep);
  const char* previous = std::getenv("TMPDIR");
  const std::string saved = previous ? previous : "";
  ::setenv("TMPDIR", keep.c_str(), 1);
  const std::string target = (dir / "removed" / "out.json").string();
  std::string message;
  try {
    hardpack::write_file_atomically(target, "the result\n");
  } catch (const std::runtime_error& error) {
    message = error.what();
  }
  if (previous) ::setenv("TMPDIR", saved.c_str(), 1);
  else ::unsetenv("TMPDIR");
  CAPTURE(message);
  const fs::path kept = keep / ("hardpack-kept-" + std::to_string(::getpid()) + "-out.json");
  CHECK(message.starts_with(target + ": cannot create "));
  CHECK(message.find("No such file or directory") != std::string::npos);
  CHECK(message.ends_with("the result is kept in " + kept.string() + " instead"));
  CHECK(read_text(kept) == "the result\n");
  CHECK(std::distance(fs::directory_iterator(keep), fs::directory_iterator()) == 1);  // no temporary left
}

TEST_CASE("stale temporaries of finished processes are removed, those of running ones and others kept") {
  const TemporaryDirectory dir("hardpack-output-files");
  const std::string dead = std::to_string(finished_pid()), alive = std::to_string(::getppid());
  const std::vector<std::string> removed = {"out.json.tmp." + dead, "out.json.checkpoint.json.tmp." + dead,
                                            "out.png.tmp." + dead + ".png"};
  const std::vector<std::string> kept = {"out.json.tmp." + alive, "out.jsonl.tmp." + dead, "other.json.tmp." + dead,
                                         "out.json.tmp." + dead + "x", "out.json.tmp." + dead + ".a.b", "out.png.tmp.0"};
  for (const std::string& name : removed) std::ofstream(dir / name) << "x";
  for (const std::string& name : kept) std::ofstream(dir / name) << "x";
  hardpack::write_file_atomically((dir / "out.json").string(), "new\n");
  hardpack::remove_stale_temporaries((dir / "out.png").string());
  for (const std::string& name : removed) CHECK_MESSAGE(!fs::exists(dir / name), name);
  for (const std::string& name : kept) CHECK_MESSAGE(fs::exists(dir / name), name);
  CHECK(read_text(dir / "out.json") == "new\n");
}

TEST_CASE("an output claim refuses inputs, missing directories and a second writer, and releases its lock") {
  const TemporaryDirectory dir("hardpack-output-files");
  const std::string input = (dir / "scene.json").string(), output = (dir / "out.json").string();
  std::ofstream(input) << "{}";
  fs::create_hard_link(input, dir / "link.json");
  fs::create_directories(dir / "sub");
  for (const std::string& same : {input, (dir / "sub" / ".." / "scene.json").string(), (dir / "link.json").string()}) {
    CAPTURE(same);
    CHECK(validation_message([&] { hardpack::OutputClaim({input}, {same}); }).find("is an input of this command") !=
          std::string::npos);
  }
  CHECK(validation_message([&] { hardpack::OutputClaim({}, {output, (dir / "sub" / ".." / "out.json").string()}); })
            .find("given for two outputs") != std::string::npos);
  CHECK(validation_message([&] { hardpack::OutputClaim({}, {(dir / "none" / "out.json").string()}); })
            .ends_with("cannot write into " + (dir / "none").string() + ": No such file or directory"));
  CHECK(validation_message([&] { hardpack::OutputClaim({}, {(dir / "sub").string()}); }).find("is a directory") !=
        std::string::npos);
  CHECK(validation_message([&] { hardpack::OutputClaim({}, {}, {(dir / "scene.json" / "plots").string()}); })
            .find("is not a directory") != std::string::npos);
  {
    const hardpack::OutputClaim claim({input}, {output}, {(dir / "plots" / "deeper").string()});
    CHECK(read_text(output + ".lock") == std::to_string(::getpid()) + "\n");
    // flock locks belong to the open file: a second open, as by another process, is refused.
    CHECK(validation_message([&] { hardpack::OutputClaim({}, {output}); })
              .find("process " + std::to_string(::getpid()) + " is writing it") != std::string::npos);
    CHECK(fs::exists(output + ".lock"));
  }
  CHECK_FALSE(fs::exists(output + ".lock"));
  CHECK_FALSE(fs::exists(dir / "plots"));  // checked, not created
  // A claim refused on its second output releases its first.
  CHECK_THROWS_AS(hardpack::OutputClaim({}, {output, (dir / "none" / "x.json").string()}), hardpack::ValidationError);
  CHECK_FALSE(fs::exists(output + ".lock"));
  const hardpack::OutputClaim again({}, {output});
}
