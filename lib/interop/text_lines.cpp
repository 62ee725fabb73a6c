#include "interop/text_lines.hpp"

#include <algorithm>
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

namespace {

// The significant digits of a decimal number (no leading or trailing zeros; empty for zero) and the
// power of ten of its last written digit.
struct DecimalDigits {
  std::string significant;
  int first_power = 0;  // power of ten of the first significant digit
  int last_written_power = 0;
};

DecimalDigits decimal_digits(std::string_view text) {
  DecimalDigits result;
  const std::size_t exponent_at = text.find_first_of("eE");
  int exponent = 0;
  if (exponent_at != std::string_view::npos) {
    std::string_view exponent_text = text.substr(exponent_at + 1);
    if (!exponent_text.empty() && exponent_text.front() == '+') exponent_text.remove_prefix(1);
    std::from_chars(exponent_text.data(), exponent_text.data() + exponent_text.size(), exponent);
  }
  const std::string_view mantissa = text.substr(0, exponent_at);
  const std::size_t point = mantissa.find('.');
  const int integer_digits = static_cast<int>(point == std::string_view::npos ? mantissa.size() : point) -
                             (!mantissa.empty() && (mantissa.front() == '-' || mantissa.front() == '+'));
  int power = exponent + integer_digits - 1;  // of the next mantissa digit
  result.last_written_power = power + 1;
  for (char c : mantissa) {
    if (c < '0' || c > '9') continue;
    if (!result.significant.empty() || c != '0') {
      if (result.significant.empty()) result.first_power = power;
      result.significant += c;
    }
    result.last_written_power = power--;
  }
  while (!result.significant.empty() && result.significant.back() == '0') result.significant.pop_back();
  return result;
}

}  // namespace

WrittenPrecision written_precision(std::string_view text) {
  const DecimalDigits written = decimal_digits(text);
  const DecimalDigits exact = decimal_digits(format_double(parse_finite(text).value_or(NAN)));
  constexpr int fewest_significant_digits = 6;  // %g
  const double half_unit =
      written.significant.empty()
          ? 0.0
          : 0.5 * std::pow(10.0, std::min(written.last_written_power, written.first_power - fewest_significant_digits + 1));
  return {half_unit,
          written.significant == exact.significant && written.first_power == exact.first_power};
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
