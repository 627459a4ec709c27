// The bound on the OpenMP threads of a run.
#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "cli/commands.hpp"

namespace gs::cli {

int max_threads() { return 4 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

std::string threads_problem(long long n) {
  if (n < 1) return fmt::format("{} is not a number of threads: give 1 or more", n);
  if (n > max_threads())
    return fmt::format("{} threads are more than this machine can run: at most {} (4 per hardware thread, of which "
                       "it has {})",
                       n, max_threads(), max_threads() / 4);
  return "";
}

}  // namespace gs::cli
