#pragma once
// The post-processing subcommands of the command-line program (each in its own file).
#include <string>

namespace gs::cli {

struct AnalyseOptions {
  std::string run;             // run folder
  std::string reference;       // CSV of a measured profile (z [m], u [m/s][, dudz [1/s]]); empty: the column model
  double window_start = -1.0;  // s; negative: the case's analysis.window_start
  double window_end = -1.0;    // s; negative: the case's analysis.window_end (or the last snapshot)
};

// `gravelsph analyse RUN`: the measuring-zone analysis of an open-channel run (Sections 5.1, 5.3-5.5),
// written to RUN/analysis/ and summarised on the terminal.
int analyse(const AnalyseOptions& options);

// `gravelsph report RUN`: analyses the run if needed, then writes RUN/report/report.md with its figures.
int report(const AnalyseOptions& options);

}  // namespace gs::cli
