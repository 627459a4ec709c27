// `gravelsph analyse RUN` and `gravelsph report RUN`.
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>

#include "analysis/open_channel_analysis.hpp"
#include "analysis/standing_wave_analysis.hpp"
#include "case/case_schema.hpp"
#include "cli/commands.hpp"
#include "cli/script_path.hpp"
#include "config/case_file.hpp"
#include "io/manifest.hpp"

namespace gs::cli {

namespace fs = std::filesystem;

int analyse(const AnalyseOptions& o) {
  io::note_written_folder(fs::path(o.run) / "analysis");
  if (config::CaseFile::load(fs::path(o.run) / "resolved.toml", case_schema()).string("geometry.type") ==
      "standing_wave") {
    const StandingWaveAnalysis a = analyse_standing_wave(o.run);
    write_standing_wave_analysis(o.run, a);
    fmt::print(stderr, "{}\n", describe(a));
    std::cout << (fs::path(o.run) / "analysis").string() << std::endl;
    return 0;
  }
  const OpenChannelAnalysis a = analyse_open_channel(o.run, {o.window_start, o.window_end, o.reference});
  write_open_channel_analysis(o.run, a);
  fmt::print(stderr, "{}\n", describe(a));
  std::cout << (fs::path(o.run) / "analysis").string() << std::endl;
  return 0;
}

// The report's figures and Markdown come from the script report.py (matplotlib).
int report(const AnalyseOptions& o) {
  io::note_written_folder(fs::path(o.run) / "analysis");
  io::note_written_folder(fs::path(o.run) / "report");
  const OpenChannelAnalysis a = analyse_open_channel(o.run, {o.window_start, o.window_end, o.reference});
  write_open_channel_analysis(o.run, a);
  fmt::print(stderr, "{}\n", describe(a));
  const fs::path script = script_path("report.py");
  const std::string command = fmt::format("/usr/bin/python3 '{}' '{}'", script.string(), o.run);
  if (std::system(command.c_str()) != 0) throw std::runtime_error(fmt::format("the report script failed: {}", command));
  std::cout << (fs::path(o.run) / "report" / "report.md").string() << std::endl;
  return 0;
}

}  // namespace gs::cli
