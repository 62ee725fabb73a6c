#pragma once
// Line-by-line reading of the text formats, with errors that name the file and the line, and the
// number formatting their writers share.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/packing.hpp"

namespace hardpack {

// Fields of a line split at any of the separator characters; empty fields are dropped.
std::vector<std::string_view> split_fields(std::string_view text, std::string_view separators = " \t\r");

// A whole string as a finite number, if it is one.
std::optional<double> parse_finite(std::string_view text);

// 17 significant digits: every double written this way reads back to itself.
std::string format_double(double x);

// How precisely a decimal number is written. half_unit bounds how far the value read may lie from the
// value the writer rounded: half a unit in the last digit written, or in the 6th significant digit
// when fewer are written (LIGGGHTS's %g keeps 6 and strips trailing zeros); 0 for zero, which %g
// writes only for zero. "8.15443" -> 5e-6, "10" -> 5e-5, "1.0000000000000000e+01" -> 5e-16.
// full_precision: the text has the significant digits that format_double writes for the value it
// reads as (trailing zeros aside), so it comes from a writer that keeps every double (LAMMPS's
// %.16e, hardpack's %.17g), not one that rounds (LIGGGHTS's %g).
struct WrittenPrecision {
  double half_unit;
  bool full_precision;
};
// Of a field that parse_finite accepts.
WrittenPrecision written_precision(std::string_view text);

// Appends the separator and x at 17 significant digits: the writers' row builder.
void append_number(std::string& text, double x, char separator = ' ');

// Appends particle i's " x y z" (z = 0 for a 2D packing): the row of the three-coordinate formats.
void append_xyz(std::string& text, const Packing& packing, std::size_t i);

// Throws ValidationError "path:line: what".
[[noreturn]] void fail_at_line(const std::string& path, std::size_t line, const std::string& what);

class TextLines {
 public:
  explicit TextLines(const std::string& path);  // throws std::runtime_error when the file cannot be opened

  // Advances to the next line; false at the end of the file.
  bool next();
  // Advances to the next line, failing with "expected <what>" at the end of the file.
  void require_next(const std::string& what);

  const std::string& line() const { return line_; }
  std::size_t number() const { return number_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& what) const { fail_at_line(path_, number_, what); }

  // A whole field as a finite number (or a non-negative integer), else fails with
  // "expected <what>, got '<field>'".
  double to_number(std::string_view field, const std::string& what) const;
  std::uint64_t to_count(std::string_view field, const std::string& what) const;

 private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  std::size_t number_ = 0;
};

}  // namespace hardpack
