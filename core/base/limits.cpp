#include <hydronet/base/limits.hpp>

#include <unistd.h>

namespace hydronet {

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
}

double usable_memory_bytes() {
  const std::uint64_t m = physical_memory_bytes();
  return static_cast<double>(m > 0 ? m : kAssumedMemoryBytes);
}

}  // namespace hydronet
