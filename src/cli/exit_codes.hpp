#pragma once
// The exit status of every command, one contract (stated in `gravelsph --help` and README.md):
//   0   success
//   1   run error: the command started and failed (a write failed, the solution diverged, an analysis
//       or a report script failed, a study variant failed)
//   2   bad input: refused before anything ran or was written: the case file, the command line, or a
//       run folder that cannot be used as asked (taken, in use, holding files of its own, no good
//       checkpoint, a case that differs from its checkpoint's)
//   130 interrupted (Ctrl-C or SIGTERM): the run stopped after its step, with a checkpoint
// std::invalid_argument and config::CaseError are bad input; RunFailed and any other error are run errors.
#include <stdexcept>

namespace gs::cli {

inline constexpr int exit_success = 0;
inline constexpr int exit_run_error = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_interrupted = 130;

inline constexpr const char* exit_contract =
    "Exit status: 0 success; 1 run error (the command started and failed: a write, a diverged solution, an "
    "analysis, a study variant); 2 bad input (refused before anything ran: the case file, the command line, or a "
    "run folder that cannot be used as asked); 130 interrupted (Ctrl-C: the run stopped with a checkpoint).\n";

// An error of a command that had started its work: a run error whatever its cause.
class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gs::cli
