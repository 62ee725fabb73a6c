#pragma once
// One parser for the command lines of every sub-command. A command declares its positional arguments
// and its options once (name, short alias, value placeholder, help text, the default --help shows, a
// setter that parses and validates the value); the parser gives `-h`/`--help` (the command's usage on
// stdout, then HelpShown) and refuses as bad input (ValidationError naming the argument): an unknown
// option, an option without its value, an option given twice unless declared repeatable, two options
// declared exclusive, a missing required option or argument, an extra argument, a value its setter
// rejects ("--threads: must be ..."). An option's value is the next argument whatever it starts with
// ("-0.1"), unless that is one of the command's own options, or follows "=" ("--threads=2"); after
// "--" every argument is positional.
#include <cstdint>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

// Thrown by CommandLine::parse once it has printed the usage for -h or --help: the command exits 0.
struct HelpShown {};

// Parses and validates one value (a flag's is ""), storing it; throws ValidationError saying what the
// value must be (the parser puts the option's name in front).
using Setter = std::function<void(const std::string& value)>;

struct Option {
  std::string name{};                 // "--output"
  std::string alias{};                // "-o", or empty
  std::string value{};                // placeholder of the value in --help ("FILE"); empty: a flag
  std::string help{};                 // one sentence, no final full stop
  std::string default_shown{};        // "(default: ...)" in --help; empty: none shown
  bool required = false;
  bool repeatable = false;            // each occurrence calls the setter; else a second one is an error
  std::vector<std::string> excludes{};  // options that cannot be given with this one
  Setter set{};
};

struct Positional {
  enum class Count { one, optional, one_or_more };
  std::string name{};  // "SCENE.json"
  std::string help{};
  Count count = Count::one;
  Setter set{};
};

class CommandLine {
 public:
  // `command` as typed ("generate", "bench engine"); its one-line summary is the command table's.
  explicit CommandLine(std::string command);

  // A paragraph of --help after the summary.
  CommandLine& describe(std::string paragraph);
  // Positional arguments are taken in the order declared; a one_or_more one takes the rest.
  CommandLine& argument(Positional positional);
  CommandLine& option(Option option);

  void parse(const Arguments& args);
  // Whether the last parse saw this option (by its name).
  bool given(const std::string& name) const { return given_.count(name) > 0; }
  std::string usage() const;

 private:
  const Option* find(const std::string& word) const;
  std::string command_;
  std::string summary_;
  std::vector<std::string> paragraphs_;
  std::vector<Positional> positionals_;
  std::vector<Option> options_;
  std::set<std::string> given_;
};

// "  SPEC                        help" with the help wrapped in its column: a line of --help.
std::string help_line(const std::string& spec, const std::string& help);

// Setters for the common cases: the text as given; a flag's fixed value.
inline Setter store(std::string& target) {
  return [&target](const std::string& value) { target = value; };
}
template <class T>
Setter set_to(T& target, T value) {
  return [&target, value](const std::string&) { target = value; };
}

// The values: the whole text must be the value; numbers as std::from_chars reads them (no sign '+',
// no spaces, no hexadecimal), finite ("1e400", "abc", "3x" are refused).

// An interval of numbers whose ends are open or closed; an infinite end is no bound.
inline constexpr double unbounded = std::numeric_limits<double>::infinity();
struct Interval {
  double lowest = -unbounded, highest = unbounded;
  bool lowest_open = false, highest_open = false;
  std::string text() const;  // "(0, 1)", "> 0", ">= 0"
};
inline constexpr Interval positive{0, unbounded, true, false};

double number_value(const std::string& text, const Interval& allowed = {});
std::int64_t integer_value(const std::string& text, std::int64_t lowest,
                           std::int64_t highest = std::numeric_limits<std::int64_t>::max());
// Comma-separated items, empty ones dropped: "4,6" -> {"4", "6"}.
std::vector<std::string> list_value(const std::string& text);

// A value named from a list: "all", "contacts".
template <class T>
using Choices = std::vector<std::pair<std::string, T>>;
// "a|b|c": the placeholder of a choice.
std::string choice_placeholder(const std::vector<std::string>& names);
[[noreturn]] void reject_choice(const std::string& text, const std::vector<std::string>& names);

template <class T>
std::vector<std::string> choice_names(const Choices<T>& choices) {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  return names;
}
template <class T>
T choice_value(const std::string& text, const Choices<T>& choices) {
  for (const auto& [name, value] : choices)
    if (text == name) return value;
  reject_choice(text, choice_names(choices));
}
template <class T>
std::string choice_name(const T& value, const Choices<T>& choices) {
  for (const auto& [name, v] : choices)
    if (v == value) return name;
  return "";
}

// A default as --help shows it: %g.
std::string shown(double value);

}  // namespace hardpack::cli
