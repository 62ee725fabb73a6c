#pragma once
// Bad input: a scene, packing or option that fails validation (the CLI exits with status 2).
// what() is "key.path: must be ..., got ...", prefixed with the file name where there is one.
#include <stdexcept>

namespace hardpack {

class ValidationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hardpack
