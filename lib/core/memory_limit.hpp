#pragma once
// Resource limits refused up front: a run that would need more memory than the machine has is
// refused before it starts, instead of dying with std::bad_alloc (or being killed) after it has run.
#include <cstdint>
#include <string>

namespace hardpack {

// The machine's physical memory (sysconf: pages times page size), in bytes.
std::uint64_t physical_memory_bytes();

// Throws a ValidationError naming `field` (e.g. "particles.count"), the count, the bytes needed
// (count x bytes_per_particle) and the physical memory, when the bytes needed exceed it.
void require_memory_for(const std::string& field, std::uint64_t count, double bytes_per_particle);

}  // namespace hardpack
