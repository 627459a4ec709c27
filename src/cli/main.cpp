// gravelsph: SPH for turbulent open-channel flow over and within porous gravel beds.
//   gravelsph check CASE [--set key=value]... [--expand]
//   gravelsph run CASE [--out DIR] [--threads N] [--set key=value]... [--overwrite]
//   gravelsph run --resume RUN [--threads N] [--set numerics.end_time=T]
//   gravelsph column CASE [--discharge q] [--out FILE] [--cells N] [--fit KEY]
//   gravelsph analyse RUN [--reference CSV] [--from T0] [--to T1]
//   gravelsph report RUN [--reference CSV] [--from T0] [--to T1]
//   gravelsph study STUDY [--out DIR] [--jobs N] [--threads N] [--only TEXT]... [--set key=value]...
//   gravelsph params      (the parameter reference, Markdown)
//   gravelsph --version
// Every command exits with the status of cli/exit_codes.hpp.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "case/case_schema.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "config/case_file.hpp"
#include "config/suggest.hpp"

namespace {

using namespace gs::cli;

void add_case_args(CLI::App* cmd, CaseArgs& a) {
  cmd->add_option("CASE", a.file, "case file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", a.overrides, "override a case parameter: section.key=value (TOML value)");
}

// --threads N: a number of threads this machine can run.
CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& text) {
        long long n = 0;
        if (!CLI::detail::lexical_cast(text, n)) return fmt::format("{} is not a number of threads", text);
        return threads_problem(n);
      },
      fmt::format("1 to {}", max_threads()));
}

// A first argument that names no command: say so, with the nearest command, instead of CLI11's
// "a subcommand is required".
bool unknown_command(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), word) != names.end()) return false;
  std::string message = fmt::format("error: '{}' is not a gravelsph command", word);
  if (const auto nearest = gs::config::closest(word, names))
    message += fmt::format("; did you mean '{}'?", names[*nearest]);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  std::cerr << message << "\ncommands: " << list << " (gravelsph --help describes them)\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gravelsph: SPH of turbulent open-channel flow over and within porous gravel beds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "print the version and the commit it was built from");
  app.footer(exit_contract);
  CheckArgs check_args;
  RunArgs run_args;
  auto* check_cmd = app.add_subcommand("check", "validate a case file without running it");
  add_case_args(check_cmd, check_args.case_args);
  check_cmd->add_flag("--expand", check_args.expand,
                      "print the case with every parameter, its built-in tank layout (dam_break, still_water) "
                      "written as the shapes it is built from, to copy and change");
  auto* run_cmd = app.add_subcommand("run", "run a case, or continue a run from its checkpoint");
  auto* case_opt = run_cmd->add_option("CASE", run_args.case_args.file, "case file (TOML)")->check(CLI::ExistingFile);
  run_cmd->add_option("--set", run_args.case_args.overrides,
                      "override a case parameter: section.key=value (TOML value)");
  auto* out_opt =
      run_cmd->add_option("--out", run_args.out, "run folder (default runs/<case.name>, numbered if taken)");
  run_cmd
      ->add_option("--threads", run_args.threads,
                   fmt::format("OpenMP threads (default: all cores; at most {}, 4 per hardware thread)", max_threads()))
      ->check(thread_count());
  auto* overwrite_opt = run_cmd->add_flag(
      "--overwrite", run_args.overwrite,
      "replace an earlier run's folder: removes what its manifest.txt lists, refuses a folder holding anything else");
  run_cmd
      ->add_option("--resume", run_args.resume,
                   "continue the run in this folder from its checkpoint.h5 (or the one before, if that one is "
                   "damaged), to its end time or a new one (--set numerics.end_time=T)")
      ->check(CLI::ExistingDirectory)
      ->excludes(case_opt)
      ->excludes(out_opt)
      ->excludes(overwrite_opt);
  auto* params_cmd = app.add_subcommand("params", "print the reference of every case parameter (Markdown)");
  CaseArgs column_args;
  double discharge = 0.0;
  std::string column_out, fit_key;
  int cells = 800;
  auto* column_cmd =
      app.add_subcommand("column",
                         "solve the 1D column model of a uniform or open channel (steady double-averaged "
                         "momentum)");
  add_case_args(column_cmd, column_args);
  column_cmd
      ->add_option("--discharge", discharge, "find the water surface that carries this discharge per unit width, m^2/s")
      ->check(CLI::PositiveNumber);
  column_cmd->add_option("--out", column_out, "CSV file of the profile (default <case.name>_column.csv)");
  column_cmd->add_option("--cells", cells, "grid cells between the bottom and the surface")
      ->check(CLI::Range(10, 1000000));
  column_cmd->add_option("--fit", fit_key,
                         "find the value of this numeric [bed] or [turbulence] parameter at which the column carries "
                         "the case's discharge (or --discharge) at its water surface");
  AnalyseOptions analyse_options;
  auto add_analysis_args = [&](CLI::App* cmd) {
    cmd->add_option("RUN", analyse_options.run, "run folder")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--reference", analyse_options.reference,
                    "measured profile, CSV with columns z [m], u [m/s] and optionally dudz [1/s] (default: the "
                    "column model at the run's own depth)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--from", analyse_options.window_start, "start of the averaging window, s (default: the case's)");
    cmd->add_option("--to", analyse_options.window_end, "end of the averaging window, s (default: the case's)");
  };
  auto* analyse_cmd = app.add_subcommand("analyse", "analyse an open-channel run's measuring zone (Section 5)");
  add_analysis_args(analyse_cmd);
  auto* report_cmd = app.add_subcommand("report", "write a run's report with figures (analyses it first)");
  add_analysis_args(report_cmd);
  StudyOptions study_options;
  auto* study_cmd = app.add_subcommand(
      "study", "run the variants of a study file as separate runs, analyse them and write one comparison report");
  study_cmd->add_option("STUDY", study_options.file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  study_cmd->add_option("--out", study_options.out, "study folder (default runs/<study.name>)");
  study_cmd->add_option("--jobs", study_options.jobs, "runs at once (default: the cores over the threads per run)")
      ->check(CLI::PositiveNumber);
  study_cmd->add_option("--threads", study_options.threads, "OpenMP threads of each run (default: the study file's)")
      ->check(thread_count());
  study_cmd->add_option("--set", study_options.overrides,
                        "override a case parameter of every variant: section.key=value (TOML value)");
  study_cmd->add_option("--only", study_options.only,
                        "run only the variants whose names contain one of these texts (the table lists all)");

  if (unknown_command(app, argc, argv)) return exit_bad_input;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too, with status 0; a usage error is bad input.
    return app.exit(e) == 0 ? exit_success : exit_bad_input;
  }

  try {
    if (*check_cmd) return check(check_args);
    if (*run_cmd) return run(run_args);
    if (*column_cmd)
      return fit_key.empty() ? column(column_args, discharge, column_out, cells)
                             : column_fit(column_args, fit_key, discharge);
    if (*analyse_cmd) return analyse(analyse_options);
    if (*report_cmd) return report(analyse_options);
    if (*study_cmd) return study(study_options);
    if (*params_cmd) {
      std::cout << gs::parameter_reference();
      return exit_success;
    }
  } catch (const gs::config::CaseError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  } catch (const RunFailed& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_run_error;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_run_error;
  }
  return exit_success;
}
