#include "command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "interop/text_lines.hpp"

namespace hardpack::cli {
namespace {

constexpr std::size_t page_width = 100;
constexpr std::size_t help_column = 30;

// Text wrapped at spaces to the page width, its lines after the first indented to `indent`.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t first_column) {
  std::string out;
  std::size_t column = first_column;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (column > indent && column + 1 + word.size() > page_width) {
      out += '\n';
      out.append(indent, ' ');
      column = indent;
    } else if (column > indent) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
    start = end + 1;
  }
  return out;
}

bool is_help(const std::string& word) { return word == "-h" || word == "--help"; }

}  // namespace

std::string help_line(const std::string& spec, const std::string& help) {
  std::string line = "  " + spec;
  if (line.size() + 1 >= help_column) line += "\n" + std::string(help_column, ' ');
  else line += std::string(help_column - line.size(), ' ');
  return line + wrapped(help, help_column, help_column) + "\n";
}

CommandLine::CommandLine(std::string command) : command_(std::move(command)) {
  const auto& commands = all_commands();
  const auto entry = std::find_if(commands.begin(), commands.end(), [&](const Command& c) { return command_ == c.name; });
  if (entry == commands.end()) throw std::logic_error("CommandLine: no command '" + command_ + "' in the command table");
  summary_ = entry->summary;
}

CommandLine& CommandLine::describe(std::string paragraph) {
  paragraphs_.push_back(std::move(paragraph));
  return *this;
}

CommandLine& CommandLine::argument(Positional positional) {
  positionals_.push_back(std::move(positional));
  return *this;
}

CommandLine& CommandLine::option(Option option) {
  options_.push_back(std::move(option));
  return *this;
}

const Option* CommandLine::find(const std::string& word) const {
  for (const Option& o : options_)
    if (word == o.name || (!o.alias.empty() && word == o.alias)) return &o;
  return nullptr;
}

void CommandLine::parse(const Arguments& args) {
  given_.clear();
  const auto end_of_options = std::find(args.begin(), args.end(), "--");
  if (std::any_of(args.begin(), end_of_options, is_help)) {
    std::fputs(usage().c_str(), stdout);
    throw HelpShown{};
  }
  std::vector<std::string> words;  // the positional arguments
  bool options_ended = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& word = args[k];
    if (options_ended || word.size() < 2 || word[0] != '-') {
      words.push_back(word);
      continue;
    }
    if (word == "--") {
      options_ended = true;
      continue;
    }
    const std::size_t equals = word.rfind("--", 0) == 0 ? word.find('=') : std::string::npos;
    const std::string spelled = word.substr(0, equals);
    const Option* option = find(spelled);
    if (!option) throw ValidationError("unknown option " + spelled + " (hardpack " + command_ + " --help lists the options)");
    if (given_.count(option->name) && !option->repeatable) throw ValidationError(option->name + ": given twice");
    for (const std::string& other : option->excludes)
      if (given_.count(other)) throw ValidationError(option->name + ": cannot be given with " + other);
    given_.insert(option->name);
    std::string value;
    if (option->value.empty()) {
      if (equals != std::string::npos) throw ValidationError(option->name + ": takes no value, got '" + word + "'");
    } else if (equals != std::string::npos) {
      value = word.substr(equals + 1);
    } else {
      if (k + 1 >= args.size() || find(args[k + 1]) || args[k + 1] == "--")
        throw ValidationError(option->name + ": needs a value (" + option->value + ")");
      value = args[++k];
    }
    try {
      option->set(value);
    } catch (const ValidationError& e) {
      throw ValidationError(option->name + ": " + e.what());
    }
  }
  for (const Option& o : options_) {
    if (!o.required || given_.count(o.name)) continue;
    throw ValidationError((o.alias.empty() ? o.name : o.alias) + (o.value.empty() ? "" : " " + o.value) + " is required");
  }
  std::size_t next = 0;
  for (const Positional& p : positionals_) {
    if (next == words.size()) {
      if (p.count != Positional::Count::optional) throw ValidationError(p.name + " is required");
      continue;
    }
    const std::size_t last = p.count == Positional::Count::one_or_more ? words.size() : next + 1;
    for (; next < last; ++next) p.set(words[next]);
  }
  if (next < words.size()) throw ValidationError("unexpected argument " + words[next]);
}

std::string CommandLine::usage() const {
  std::string synopsis = "usage: hardpack " + command_;
  for (const Positional& p : positionals_)
    synopsis += " " + (p.count == Positional::Count::optional ? "[" + p.name + "]"
                       : p.count == Positional::Count::one_or_more ? p.name + " ..."
                                                                   : p.name);
  for (const Option& o : options_)
    if (o.required) synopsis += " " + (o.alias.empty() ? o.name : o.alias) + (o.value.empty() ? "" : " " + o.value);
  synopsis += " [options]";
  std::string text = wrapped(synopsis, 4, 0) + "\n\n" + wrapped(summary_, 0, 0) + "\n";
  for (const std::string& paragraph : paragraphs_) text += '\n' + wrapped(paragraph, 0, 0) + '\n';
  if (!positionals_.empty()) {
    text += "\narguments:\n";
    for (const Positional& p : positionals_) text += help_line(p.name, p.help);
  }
  text += "\noptions:\n";
  for (const Option& o : options_) {
    std::string spec = (o.alias.empty() ? "" : o.alias + ", ") + o.name + (o.value.empty() ? "" : " " + o.value);
    std::string help = o.help;
    if (o.required) help += " (required)";
    if (!o.default_shown.empty()) help += " (default: " + o.default_shown + ")";
    if (o.repeatable) help += " (repeatable)";
    text += help_line(spec, help);
  }
  text += help_line("-h, --help", "this help");
  return text;
}

std::string Interval::text() const {
  const auto number = [](double x) { return shown(x); };
  if (std::isinf(highest)) return (lowest_open ? "> " : ">= ") + number(lowest);
  if (std::isinf(lowest)) return (highest_open ? "< " : "<= ") + number(highest);
  return (lowest_open ? '(' : '[') + number(lowest) + ", " + number(highest) + (highest_open ? ')' : ']');
}

double number_value(const std::string& text, const Interval& allowed) {
  const std::optional<double> value = parse_finite(text);
  const bool inside = value && (allowed.lowest_open ? *value > allowed.lowest : *value >= allowed.lowest) &&
                      (allowed.highest_open ? *value < allowed.highest : *value <= allowed.highest);
  if (!inside) {
    const bool below = std::isinf(allowed.lowest), above = std::isinf(allowed.highest);
    const std::string range = below && above ? "" : (below || above ? " " : " in ") + allowed.text();
    throw ValidationError("must be a number" + range + ", got '" + text + "'");
  }
  return *value;
}

std::int64_t integer_value(const std::string& text, std::int64_t lowest, std::int64_t highest) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty() || value < lowest || value > highest) {
    const std::string range = highest == std::numeric_limits<std::int64_t>::max()
                                  ? ">= " + std::to_string(lowest)
                                  : "in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]";
    throw ValidationError("must be an integer " + range + ", got '" + text + "'");
  }
  return value;
}

std::vector<std::string> list_value(const std::string& text) {
  std::vector<std::string> items;
  for (std::string_view field : split_fields(text, ",")) items.emplace_back(field);
  return items;
}

std::string choice_placeholder(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : "|") + name;
  return text;
}

void reject_choice(const std::string& text, const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t k = 0; k < names.size(); ++k)
    list += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  throw ValidationError("must be " + list + ", got '" + text + "'");
}

std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace hardpack::cli
