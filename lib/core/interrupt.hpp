#pragma once
// The process's interrupt: one flag, set by SIGINT and SIGTERM once install_interrupt_handlers() has
// run, and polled by every long loop (the compression at its checkpoint windows, every CLP iteration,
// MC iterations, enumeration trials, the certificate's pieces, the analysis' sections). A loop that
// sees it stops where what it has is still valid; the command then writes that, marked interrupted,
// and exits with status 130. A second signal ends the process at once (status 130, nothing written),
// for the stretches that cannot poll (a CHOLMOD factorisation, a CGAL tessellation).
#include <stdexcept>
#include <string>

namespace hardpack {

// SIGINT and SIGTERM set the flag from now on (idempotent).
void install_interrupt_handlers();

bool interrupt_requested();
// What the handlers do; a library caller (or a test) may request an interrupt itself.
void request_interrupt();
// Clears the flag: a library caller that handled an interrupt and carries on (tests).
void clear_interrupt();

// What a computation that has nothing valid to return throws when it sees the flag; what() names the
// phase it was in.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& phase) : std::runtime_error("interrupted during " + phase), phase_(phase) {}
  const std::string& phase() const { return phase_; }

 private:
  std::string phase_;
};

// Throws Interrupted(phase) when an interrupt was requested.
void throw_if_interrupted(const char* phase);

}  // namespace hardpack
