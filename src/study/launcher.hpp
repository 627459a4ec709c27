#pragma once
// Runs child processes of this program, at most `jobs` at once, each with its standard output and
// error going to a log file, and reports each one's end.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gs::study {

struct Job {
  std::string name;
  std::vector<std::string> arguments;  // after the program's name
  std::filesystem::path log;           // appended to
};

struct JobEnd {
  std::string name;
  int exit_code = 0;  // 128 + the signal when a signal ended it
  int signal = 0;     // the signal that ended it, 0 when it exited
  double seconds = 0.0;
};

// "SIGSEGV (Segmentation fault)": a signal's name and description.
std::string signal_name(int signal);

// Runs executable with each job's arguments, at most jobs at a time, in order; calls started(job,
// running) as each starts and ended(end) as each ends. Each child runs in its own process group. Once
// stop() returns true no job is started, the running ones get one SIGINT (gravelsph run then stops
// cleanly after its step, with a checkpoint) and are waited for. Returns the ends of the jobs that ran.
std::vector<JobEnd> run_jobs(const std::filesystem::path& executable, const std::vector<Job>& jobs, int max_jobs,
                             const std::function<void(const Job&, int running)>& started,
                             const std::function<void(const JobEnd&)>& ended, const std::function<bool()>& stop);

// This program's executable: /proc/self/exe, which a child of this process execs as the same program.
std::filesystem::path this_executable();

}  // namespace gs::study
