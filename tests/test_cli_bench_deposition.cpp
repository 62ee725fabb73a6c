// `hardpack bench deposition --particles 200` as users run it: it exits 0 and its row says the pour
// settled, with collisions and wall contacts counted and a bulk phi between poured random packing's
// loosest (0.55) and the Kepler bound (pi / sqrt 18); the NVE baseline beside it is positive.
// No timed assertion: the figures are a benchmark's.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "support/temporary_directory.hpp"
#include "support/text_file.hpp"

namespace {

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::stringstream in(row);
  std::string cell;
  std::getline(in, cell, '|');  // before the first bar
  while (std::getline(in, cell, '|')) {
    const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    if (first != std::string::npos) cells.push_back(cell.substr(first, last - first + 1));
  }
  return cells;
}

}  // namespace

TEST_CASE("bench deposition --particles 200 settles, with a bulk phi of a poured packing") {
  const hardpack::testing::TemporaryDirectory dir("hardpack-bench-deposition");
  const std::string table = (dir / "table.md").string();
  const std::string command = "timeout -s KILL 300 '" HARDPACK_CLI "' bench deposition --particles 200 > '" + table + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const std::string text = hardpack::testing::read_text(table);
  MESSAGE(text);
  const std::string row = text.substr(text.find("| 200 |"));
  const std::vector<std::string> cells = cells_of(row.substr(0, row.find('\n')));
  REQUIRE(cells.size() == 11);
  CHECK(cells[2] == "yes");
  CHECK(std::stod(cells[4]) > 200);  // collisions
  CHECK(std::stod(cells[5]) > 0);    // wall contacts: the floor
  const double bulk = std::stod(cells[7]);
  CHECK(bulk > 0.55);
  CHECK(bulk < M_PI / std::sqrt(18.0));
  CHECK(std::stod(cells[8]) > 0);    // the NVE baseline, before (/ after)
  CHECK(std::stod(cells[10]) > 0);   // NVE after / before: the same-run drift
}
