#pragma once
// The subcommands of the command-line program (each in its own file) and what they share. Each returns
// its exit status or throws (cli/exit_codes.hpp).
#include <string>
#include <vector>

namespace gs::cli {

// "gravelsph VERSION (commit COMMIT)": the commit that `git describe` gave when the build was
// configured, "unknown" outside a git checkout.
std::string version_text();

// The most OpenMP threads a run may ask for: 4 per hardware thread of this machine. More would only
// slow a run down, and far more cannot be started (the OpenMP runtime fails to create them).
int max_threads();
// Why n threads cannot be used (empty when they can), for --threads and OMP_NUM_THREADS.
std::string threads_problem(long long n);

struct CaseArgs {
  std::string file;
  std::vector<std::string> overrides;
};

struct CheckArgs {
  CaseArgs case_args;
  bool expand = false;  // print the case with its preset layout written as shapes (case/expand.hpp)
};

// `gravelsph check CASE`: loads and sets up the case as `run` does, and runs nothing.
int check(const CheckArgs& a);

// What `run` is asked to do: a case into a new folder, or the continuation of a run folder.
struct RunArgs {
  CaseArgs case_args;
  std::string out;
  int threads = 0;
  bool overwrite = false;
  std::string resume;  // run folder; empty: a new run
};

// `gravelsph run`: sets up the case, takes (and locks) its run folder and runs it, or continues the run
// of a folder from its newest good checkpoint.
int run(const RunArgs& a);

// `gravelsph column CASE`: the 1D column model of a uniform or open channel, written as a CSV profile.
int column(const CaseArgs& a, double discharge, const std::string& out, int cells);
// `gravelsph column CASE --fit KEY`: the value of KEY at which the column carries the case's discharge
// (or `discharge` > 0) at its water surface, printed as `KEY = value`.
int column_fit(const CaseArgs& a, const std::string& key, double discharge);

struct AnalyseOptions {
  std::string run;             // run folder
  std::string reference;       // CSV of a measured profile (z [m], u [m/s][, dudz [1/s]]); empty: the column model
  double window_start = -1.0;  // s; negative: the case's analysis.window_start
  double window_end = -1.0;    // s; negative: the case's analysis.window_end (or the last snapshot)
};

// `gravelsph analyse RUN`: the measuring-zone analysis of an open-channel run (Sections 5.1, 5.3-5.5),
// or the period and decay of a standing-wave run against linear theory, written to RUN/analysis/ and
// summarised on the terminal.
int analyse(const AnalyseOptions& options);

// `gravelsph report RUN`: analyses the run if needed, then writes RUN/report/report.md with its figures.
int report(const AnalyseOptions& options);

struct StudyOptions {
  std::string file;                    // the study file (TOML)
  std::string out;                     // study folder; empty: runs/<study.name>
  int jobs = 0;                        // runs at once; 0: the cores over the threads per run
  int threads = 0;                     // OpenMP threads of each run; 0: the study file's (study.threads)
  std::vector<std::string> overrides;  // --set for every variant, after the study's own
  std::vector<std::string> only;       // run only the variants whose names contain one of these; empty: all
};

// `gravelsph study STUDY.toml`: runs every variant not finished yet (resuming the interrupted ones),
// analyses them, and writes STUDY_DIR/table.csv and STUDY_DIR/report.md (scripts/study_report.py).
// Returns 0 when every variant finished, 1 when one failed, 130 when interrupted.
int study(const StudyOptions& options);

}  // namespace gs::cli
