#pragma once
// Before a command runs, the outputs it will write are checked and claimed, so that no run is spent
// on a result that cannot be written or that another run would overwrite. For each output file:
//   - it must not be the same file as an input or as another output (the same path once normalised,
//     or the same device and inode when both exist): `generate scene.json -o scene.json` is refused;
//   - it must not be a directory, and its directory must exist and be writable (the system's reason);
//   - it is locked (flock on OUTPUT.lock, holding this process's PID, removed when the claim ends) for
//     the claim's lifetime; an output another process has locked is refused, naming that process;
//   - the temporary files that killed runs left beside it are removed (remove_stale_temporaries).
// For each output directory (tables, plots): it, or the nearest existing directory above it, must be a
// writable directory. Empty names (options not given) are skipped. Refusals are ValidationErrors.
#include <string>
#include <vector>

namespace hardpack {

class OutputClaim {
 public:
  OutputClaim(const std::vector<std::string>& inputs, const std::vector<std::string>& files,
              const std::vector<std::string>& directories = {});
  ~OutputClaim();
  OutputClaim(const OutputClaim&) = delete;
  OutputClaim& operator=(const OutputClaim&) = delete;

 private:
  void lock(const std::string& file);
  void release();

  struct Lock {
    std::string path;
    int descriptor;
  };
  std::vector<Lock> locks_;
};

}  // namespace hardpack
