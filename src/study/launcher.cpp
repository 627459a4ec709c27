#include "study/launcher.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>

namespace gs::study {

namespace fs = std::filesystem;

// The link itself rather than its target: it opens the running program's file even once a rebuild has
// replaced it on disk, so that every variant runs the program the study started with.
fs::path this_executable() { return "/proc/self/exe"; }

std::string signal_name(int signal) {
  const char* abbreviation = ::sigabbrev_np(signal);
  const char* description = ::strsignal(signal);
  return std::string(abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal)) +
         (description ? std::string(" (") + description + ")" : "");
}

namespace {

using steady = std::chrono::steady_clock;

pid_t start(const fs::path& executable, const Job& job) {
  fs::create_directories(job.log.parent_path());
  const int log = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open " + job.log.string() + ": " + std::strerror(errno));
  std::vector<std::string> args{"gravelsph"};  // as ps shows it, rather than /proc/self/exe
  args.insert(args.end(), job.arguments.begin(), job.arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {     // the child: only async-signal-safe calls until exec
    ::setpgid(0, 0);  // its own process group: a Ctrl-C reaches the study, which passes it on once
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(executable.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(log);
  return pid;
}

}  // namespace

std::vector<JobEnd> run_jobs(const fs::path& executable, const std::vector<Job>& jobs, int max_jobs,
                             const std::function<void(const Job&, int)>& started,
                             const std::function<void(const JobEnd&)>& ended, const std::function<bool()>& stop) {
  struct Running {
    std::size_t job;
    steady::time_point since;
  };
  std::map<pid_t, Running> running;
  std::vector<JobEnd> ends;
  std::size_t next = 0;
  bool passed_on = false;
  while (true) {
    if (!passed_on && stop()) {  // ask the running children to stop cleanly, as a Ctrl-C would
      for (const auto& r : running) ::kill(r.first, SIGINT);
      passed_on = true;
    }
    while (next < jobs.size() && static_cast<int>(running.size()) < max_jobs && !stop()) {
      running[start(executable, jobs[next])] = {next, steady::now()};
      started(jobs[next], static_cast<int>(running.size()));
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // a signal: look at stop() again
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    JobEnd end;
    end.name = jobs[it->second.job].name;
    end.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    end.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + end.signal;
    end.seconds = std::chrono::duration<double>(steady::now() - it->second.since).count();
    running.erase(it);
    ended(end);
    ends.push_back(end);
  }
  return ends;
}

}  // namespace gs::study
