// `gravelsph study STUDY.toml`: every variant of a study as its own `gravelsph run`, several at once,
// then `gravelsph analyse` where an analysis applies, the comparison table and the report.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "case/case_schema.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/script_path.hpp"
#include "config/case_file.hpp"
#include "io/counted.hpp"
#include "study/launcher.hpp"
#include "study/run_status.hpp"
#include "study/study_file.hpp"
#include "study/study_table.hpp"

namespace gs::cli {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_study_signal(int) { stop_requested = true; }

// SIGINT and SIGTERM without SA_RESTART, so that the wait for the children returns and passes them on.
void install_study_signals() {
  struct sigaction action {};
  action.sa_handler = on_study_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The last non-empty line of a log, for the progress line of a failed job.
std::string last_line(const fs::path& log) {
  std::ifstream f(log);
  std::string last;
  for (std::string line; std::getline(f, line);)
    if (!line.empty()) last = line;
  return last;
}

void say(const std::string& study, const std::string& text) { fmt::print(stderr, "study {}: {}\n", study, text); }

// The geometries `gravelsph analyse` knows.
bool analysable(const std::string& geometry) { return geometry == "open_channel" || geometry == "standing_wave"; }

struct VariantState {
  study::RunStatus before = study::RunStatus::Absent;
  std::string status;  // for the table
  std::string geometry;
};

// The job that brings a variant's run folder to its end, if any.
std::optional<study::Job> run_job(const study::Variant& v, int threads_per_run, study::RunStatus status,
                                  const fs::path& dir) {
  const fs::path folder = dir / v.name, log = dir / "logs" / (v.name + ".log");
  const std::string threads = std::to_string(threads_per_run);
  switch (status) {
    case study::RunStatus::Finished:
    case study::RunStatus::Failed:
      return std::nullopt;
    case study::RunStatus::Resumable:
      return study::Job{v.name, {"run", "--resume", folder.string(), "--threads", threads}, log};
    case study::RunStatus::Absent:
    case study::RunStatus::Restart:
      break;
  }
  study::Job job{v.name, {"run", v.case_file.string(), "--out", folder.string(), "--threads", threads}, log};
  for (const auto& o : v.overrides) {
    job.arguments.push_back("--set");
    job.arguments.push_back(o);
  }
  if (status == study::RunStatus::Restart) job.arguments.push_back("--overwrite");
  return job;
}

// The parameters of a resolved.toml without its comments: the comment lines and the "  # default" mark
// (a value read back from a resolved file counts as given).
std::string without_comments(const std::string& text) {
  static constexpr std::string_view mark = "  # default";
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '#') continue;
    if (line.ends_with(mark)) line.resize(line.size() - mark.size());
    out += line + '\n';
  }
  return out;
}

// A folder that holds a run of other parameters (from the case file or the overrides) is not the
// variant's: its resolved.toml, every parameter's value, must be the variant's. Comments (the case
// file's path among them) may differ. The folder's file is read through the schema, so that a parameter
// added to gravelsph since the run was set up takes its default there as in the variant (the run
// continues unchanged exactly when the variant keeps that default).
void check_definition(const study::Variant& v, const fs::path& folder) {
  if (!fs::exists(folder / "resolved.toml")) return;
  const auto c = config::CaseFile::load(v.case_file, case_schema(), v.overrides);
  const auto held = config::CaseFile::load(folder / "resolved.toml", case_schema());
  if (without_comments(held.resolved_toml()) != without_comments(c.resolved_toml()))
    throw std::runtime_error(fmt::format(
        "{} holds a run with other parameters than variant '{}' (its resolved.toml differs from {} with the "
        "study's --set): delete the folder or give the study another --out",
        folder.string(), v.name, v.case_file.string()));
}

}  // namespace

int study(const StudyOptions& o) {
  const study::Study s = study::load_study(o.file, o.overrides);
  const fs::path dir = o.out.empty() ? fs::path("runs") / s.name : fs::path(o.out);
  fs::create_directories(dir / "logs");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = o.threads > 0 ? o.threads : s.threads;
  if (const std::string problem = threads_problem(threads); !problem.empty())
    throw std::invalid_argument(fmt::format("{}: study.threads: {}", o.file, problem));
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, cores / threads);

  const auto selected = [&](const study::Variant& v) {
    return o.only.empty() || std::any_of(o.only.begin(), o.only.end(), [&](const std::string& text) {
             return v.name.find(text) != std::string::npos;
           });
  };
  if (std::none_of(s.variants.begin(), s.variants.end(), selected))
    throw std::runtime_error(
        fmt::format("--only: no variant of {} has a name containing {}", o.file, fmt::join(o.only, " or ")));
  std::map<std::string, VariantState> state;
  std::vector<study::Job> to_run;
  for (const auto& v : s.variants) {
    const fs::path folder = dir / v.name;
    check_definition(v, folder);
    auto& st = state[v.name];
    st.before = study::run_status(folder);
    st.status = study::to_string(st.before);
    if (!selected(v)) continue;
    if (auto job = run_job(v, threads, st.before, dir)) to_run.push_back(std::move(*job));
  }
  say(s.name, fmt::format("{}, {} to run, {} at once with {} each, in {}", io::counted(s.variants.size(), "variant"),
                          to_run.size(), jobs, io::counted(threads, "thread"), dir.string()));
  for (const auto& v : s.variants)
    if (!selected(v))
      say(s.name, fmt::format("{}: {}, not selected by --only", v.name, state[v.name].status));
    else if (!std::any_of(to_run.begin(), to_run.end(), [&](const study::Job& j) { return j.name == v.name; }))
      say(s.name, fmt::format("{}: {} already (delete {} to run it again)", v.name, state[v.name].status,
                              (dir / v.name).string()));

  install_study_signals();
  const fs::path exe = study::this_executable();
  auto stop = [] { return stop_requested.load(); };
  study::run_jobs(
      exe, to_run, jobs,
      [&](const study::Job& j, int running) {
        say(s.name,
            fmt::format("start {} ({}; {} running)", j.name,
                        state[j.name].before == study::RunStatus::Resumable ? "resumed from its checkpoint" : "new run",
                        running));
      },
      [&](const study::JobEnd& e) {
        auto& st = state[e.name];
        st.status = study::to_string(study::run_status(dir / e.name));
        // A run stopped by the study's Ctrl-C exits 130 itself; one ended by another signal crashed.
        const bool killed = e.signal != 0 && e.signal != SIGINT && e.signal != SIGTERM;
        if (killed) {
          st.status = "failed";
          say(s.name, fmt::format("FAILED {} (killed by {}) after {:.1f} s: {} (log: {})", e.name,
                                  study::signal_name(e.signal), e.seconds, last_line(dir / "logs" / (e.name + ".log")),
                                  (dir / "logs" / (e.name + ".log")).string()));
        } else if (e.exit_code == exit_interrupted || st.status == "resumable" || st.status == "restart") {
          st.status = "interrupted";
          say(s.name,
              fmt::format("{} interrupted after {:.1f} s: run the study again to continue it", e.name, e.seconds));
        } else if (e.exit_code != 0 || st.status != "finished") {
          st.status = "failed";
          say(s.name,
              fmt::format("FAILED {} (exit {}) after {:.1f} s: {} (log: {})", e.name, e.exit_code, e.seconds,
                          last_line(dir / "logs" / (e.name + ".log")), (dir / "logs" / (e.name + ".log")).string()));
        } else {
          say(s.name, fmt::format("done {} in {:.1f} s", e.name, e.seconds));
        }
      },
      stop);

  // The analyses of the finished runs that have none yet, or an older one than the run.
  std::vector<study::Job> analyses;
  for (const auto& v : s.variants) {
    auto& st = state[v.name];
    const fs::path folder = dir / v.name;
    st.geometry = study::table_row(v.name, st.status, folder).geometry;
    if (st.status != "finished" || !analysable(st.geometry)) continue;
    const fs::path summary = folder / "analysis" / "summary.toml";
    if (fs::exists(summary) && fs::last_write_time(summary) >= fs::last_write_time(folder / "summary.toml")) continue;
    analyses.push_back({v.name, {"analyse", folder.string()}, dir / "logs" / (v.name + ".analyse.log")});
  }
  if (!stop_requested)
    study::run_jobs(
        exe, analyses, jobs, [&](const study::Job& j, int) { say(s.name, fmt::format("analyse {}", j.name)); },
        [&](const study::JobEnd& e) {
          if (e.exit_code == 0) return;
          state[e.name].status = "analysis failed";
          say(s.name, fmt::format("analysis of {} FAILED (exit {}): {}", e.name, e.exit_code,
                                  last_line(dir / "logs" / (e.name + ".analyse.log"))));
        },
        stop);

  std::vector<study::TableRow> rows;
  for (const auto& v : s.variants) rows.push_back(study::table_row(v.name, state[v.name].status, dir / v.name));
  study::write_table(dir / "table.csv", rows);
  const fs::path script = script_path("study_report.py");
  const std::string command =
      fmt::format("/usr/bin/python3 '{}' '{}' --title '{}'", script.string(), dir.string(), s.name);
  if (std::system(command.c_str()) != 0) throw std::runtime_error(fmt::format("the report script failed: {}", command));
  say(s.name, fmt::format("table {}, report {}", (dir / "table.csv").string(), (dir / "report.md").string()));
  std::cout << (dir / "report.md").string() << std::endl;
  if (stop_requested) return exit_interrupted;
  // The exit status is that of the variants selected (all without --only).
  bool all_done = true;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (selected(s.variants[i]) && rows[i].status != "finished") all_done = false;
  return all_done ? exit_success : exit_run_error;
}

}  // namespace gs::cli
