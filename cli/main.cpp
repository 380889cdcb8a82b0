// hydronet: the command-line tool (cli/entry.cpp has the commands).
#include <sys/auxv.h>
#include <unistd.h>

#include <climits>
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
// turns this off, and the executed image gets it, so it never tries twice; a
// failed exec carries on as before, its environment restored.
void prefer_huge_pages(char** argv) {
  if (const char* off = std::getenv("HYDRONET_HUGE_PAGES"); off && std::strcmp(off, "0") == 0) return;
  if (getauxval(AT_SECURE) != 0) return;  // glibc ignores tunables there
  const char* given = std::getenv("GLIBC_TUNABLES");
  const std::string before = given ? given : "";
  if (before.find("glibc.malloc.hugetlb") != std::string::npos) return;  // the user's own choice
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  if (mode.find("[madvise]") == std::string::npos) return;  // "always" needs nothing, "never" allows nothing
  char exe[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (len <= 0) return;
  exe[len] = '\0';
  // Started through the dynamic loader (ld-linux.so ./hydronet): the image is the loader's.
  const char* base = std::strrchr(exe, '/');
  if (std::strncmp(base ? base + 1 : exe, "ld-", 3) == 0) return;
  const std::string tunables = before + (before.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0 || setenv("HYDRONET_HUGE_PAGES", "0", 1) != 0)
    return;
  execv(exe, argv);
  if (given)
    setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
  unsetenv("HYDRONET_HUGE_PAGES");
}

}  // namespace

int main(int argc, char** argv) {
  prefer_huge_pages(argv);
  return hydronet::cli::main_entry(argc, argv, {});
}
