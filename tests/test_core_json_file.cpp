// load_json, the one reader of every JSON input file: it must give the document nlohmann's own parser
// gives for valid files, and refuse, naming the file and the key path, what that parser would take
// silently (a key given twice), represent wrongly (1e400) or what would exhaust the stack later
// (deep nesting).
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/json_file.hpp"
#include "core/validation_error.hpp"
#include "support/temporary_directory.hpp"

namespace {

using hardpack::testing::TemporaryDirectory;
using nlohmann::json;

std::string write(const TemporaryDirectory& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// The message load_json refuses the file with; fails the test if it is accepted.
std::string refusal(const std::string& path) {
  try {
    hardpack::load_json(path);
  } catch (const hardpack::ValidationError& error) {
    return error.what();
  }
  FAIL("accepted " << path);
  return "";
}

std::string nested_arrays(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

}  // namespace

TEST_CASE("valid documents read as nlohmann's parser reads them") {
  const TemporaryDirectory dir("hardpack-json-file");
  const std::string text = R"({"a": [1, 2.5, -3e-7, {"b": null, "c": [true, "x"]}], "d": {"e": {}}, "f": []})";
  CHECK(hardpack::load_json(write(dir, "ok.json", text)) == json::parse(text));
  // The same key in different objects is no duplicate.
  const std::string siblings = R"([{"k": 1}, {"k": 2}, {"o": {"k": 3}, "k": 4}])";
  CHECK(hardpack::load_json(write(dir, "siblings.json", siblings)) == json::parse(siblings));
  // Exactly json_max_depth levels are read; one more is refused.
  const std::string deepest = nested_arrays(hardpack::json_max_depth);
  CHECK(hardpack::load_json(write(dir, "deepest.json", deepest)) == json::parse(deepest));
  const std::string too_deep = refusal(write(dir, "too-deep.json", nested_arrays(hardpack::json_max_depth + 1)));
  CHECK(too_deep.find("nested deeper than 64") != std::string::npos);
}

TEST_CASE("refusals name the file and the key path") {
  const TemporaryDirectory dir("hardpack-json-file");
  struct Case {
    std::string name, text, message;  // the message must start with the file's path and contain this
  };
  const Case cases[] = {
      {"duplicate", R"({"particles": {"count": 10, "count": 20}})", "particles.count: duplicate key"},
      {"duplicate in an array", R"({"a": [0, {"b": 1}, {"b": 2, "c": 3, "b": 4}]})", "a[2].b: duplicate key"},
      {"duplicate at the top", R"({"seed": 1, "dimension": 2, "seed": 2})", "seed: duplicate key"},
      {"overflow", R"({"particles": {"count": 1e400}})", "particles.count: the number 1e400 is beyond the range of a double"},
      {"overflow in an array", R"({"box": {"lengths": [1, 2, -1e999]}})", "box.lengths[2]: the number -1e999 is beyond"},
      {"integer overflow", R"({"seed": 1)" + std::string(400, '0') + "}", "seed: the number 1" + std::string(400, '0')},
      {"syntax", R"({"dimension": 3,, "particles": {}})", "invalid JSON at byte 17"},
      {"NaN", R"({"x": [1, NaN]})", "(in x[1]): "},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const std::string path = write(dir, c.name + ".json", c.text);
    const std::string message = refusal(path);
    CHECK(message.starts_with(path + ": "));
    CHECK(message.find(c.message) != std::string::npos);
  }
  CHECK(refusal(write(dir, "nan.json", R"({"x": NaN})")).find("NaN and Infinity are not JSON numbers") != std::string::npos);
  const std::string missing = (dir / "missing.json").string();
  CHECK(refusal(missing) == missing + ": cannot be read: No such file or directory");
  CHECK(refusal(dir.path().string()) == dir.path().string() + ": cannot be read: Is a directory");
}

TEST_CASE("100,000 nested arrays are refused at once, without exhausting the stack") {
  const TemporaryDirectory dir("hardpack-json-file");
  const std::string path = write(dir, "deep.json", nested_arrays(100000));
  const auto start = std::chrono::steady_clock::now();
  CHECK(refusal(path).find("nested deeper than") != std::string::npos);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5);
}
