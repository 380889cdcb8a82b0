#include <hydronet/base/parallel.hpp>

#include <string>

namespace hydronet {

void check_jobs(int jobs, bool zero_is_every_core) {
  if (jobs < (zero_is_every_core ? 0 : 1) || jobs > kMaxJobs)
    throw InputError::for_field("jobs", std::to_string(jobs) + ": need 1 to " + std::to_string(kMaxJobs) +
                                            (zero_is_every_core ? " (0: every core)" : ""));
}

int resolve_jobs(int jobs) {
  check_jobs(jobs, true);
  if (jobs > 0) return jobs;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace hydronet
