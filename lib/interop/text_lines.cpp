#include "interop/text_lines.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/input_file.hpp"
#include "scene/scene.hpp"

namespace hardpack {

std::vector<std::string_view> split_fields(std::string_view text, std::string_view separators) {
  std::vector<std::string_view> fields;
  std::size_t start = text.find_first_not_of(separators);
  while (start != std::string_view::npos) {
    const std::size_t end = text.find_first_of(separators, start);
    fields.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    start = end == std::string_view::npos ? end : text.find_first_not_of(separators, end);
  }
  return fields;
}

std::optional<double> parse_finite(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string format_double(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

void append_number(std::string& text, double x, char separator) {
  text += separator;
  text += format_double(x);
}

void append_xyz(std::string& text, const Packing& packing, std::size_t i) {
  for (int a = 0; a < packing.dimension; ++a) append_number(text, packing.position(i)[a]);
  if (packing.dimension == 2) text += " 0";
}

void fail_at_line(const std::string& path, std::size_t line, const std::string& what) {
  throw ValidationError(path + ":" + std::to_string(line) + ": " + what);
}

TextLines::TextLines(const std::string& path) : path_(path), in_(open_input_file(path)) {}

bool TextLines::next() {
  if (!std::getline(in_, line_)) return false;
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();  // files written on Windows
  ++number_;
  return true;
}

void TextLines::require_next(const std::string& what) {
  if (!next()) fail_at_line(path_, number_ + 1, "expected " + what + ", got the end of the file");
}

double TextLines::to_number(std::string_view field, const std::string& what) const {
  const auto value = parse_finite(field);
  if (!value) fail("expected " + what + " (a finite number), got '" + std::string(field) + "'");
  return *value;
}

std::uint64_t TextLines::to_count(std::string_view field, const std::string& what) const {
  std::uint64_t value = 0;
  const char* end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, value);
  if (error != std::errc() || stop != end)
    fail("expected " + what + " (a non-negative integer), got '" + std::string(field) + "'");
  return value;
}

}  // namespace hardpack
