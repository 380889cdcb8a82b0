// hydronet: the command-line tool (cli/entry.cpp has the commands).
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "cli/subcommands.hpp"

namespace {

// A large netlist is read into hundreds of MB of small blocks, and on virtual
// machines the first touch of each 4 KiB page is expensive: 22 % of the CPU of
// the 10^5-section explicit ladder went to page faults (docs/performance.md).
// glibc (>= 2.35) backs its heap with transparent huge pages when the tunable
// glibc.malloc.hugetlb=1 is set, which it reads only at start-up; so, where the
// kernel offers huge pages on request ("madvise"), the tool executes itself
// once more with it set. The numbers are the same bits. HYDRONET_HUGE_PAGES=0
// turns this off; a failed exec carries on as before.
void prefer_huge_pages(char** argv) {
  if (const char* off = std::getenv("HYDRONET_HUGE_PAGES"); off && std::strcmp(off, "0") == 0) return;
  const char* given = std::getenv("GLIBC_TUNABLES");
  std::string tunables = given ? given : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;  // set, by the user or by us
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  if (mode.find("[madvise]") == std::string::npos) return;  // "always" needs nothing, "never" allows nothing
  tunables += std::string(tunables.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace

int main(int argc, char** argv) {
  prefer_huge_pages(argv);
  return hydronet::cli::main_entry(argc, argv, {});
}
