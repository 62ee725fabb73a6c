#pragma once
// Every input file is opened here: one that cannot be read (missing, a directory, no permission) is a
// ValidationError "PATH: cannot be read: <the system's reason>", bad input like any other.
#include <fstream>
#include <string>

namespace hardpack {

std::ifstream open_input_file(const std::string& path);

}  // namespace hardpack
