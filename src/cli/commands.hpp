#pragma once
// The post-processing subcommands of the command-line program (each in its own file).
#include <string>
#include <vector>

namespace gs::cli {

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
