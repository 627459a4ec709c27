// gravelsph: SPH for turbulent open-channel flow over and within porous gravel beds.
//   gravelsph check CASE [--set key=value]...
//   gravelsph run CASE [--out DIR] [--threads N] [--set key=value]... [--overwrite]
//   gravelsph run --resume RUN [--threads N] [--set numerics.end_time=T]
//   gravelsph column CASE [--discharge q] [--out FILE] [--cells N]
//   gravelsph analyse RUN [--reference CSV] [--from T0] [--to T1]
//   gravelsph report RUN [--reference CSV] [--from T0] [--to T1]
//   gravelsph study STUDY [--out DIR] [--jobs N] [--threads N] [--only TEXT]... [--set key=value]...
//   gravelsph params      (the parameter reference, Markdown)
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "case/bed_setup.hpp"
#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "cli/commands.hpp"
#include "column/column_model.hpp"
#include "config/case_file.hpp"
#include "io/csv_writer.hpp"
#include "io/run_folder.hpp"
#include "sim/styles.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int exit_bad_case = 2;

struct CaseArgs {
  std::string file;
  std::vector<std::string> overrides;
};

void add_case_args(CLI::App* cmd, CaseArgs& a) {
  cmd->add_option("CASE", a.file, "case file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", a.overrides, "override a case parameter: section.key=value (TOML value)");
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

std::string particle_counts(const gs::ParticleSet& ps) {
  return fmt::format("{} particles ({} fluid, {} wall)", ps.size(), ps.count(gs::Kind::Fluid),
                     ps.count(gs::Kind::Wall));
}

int check(const CaseArgs& a) {
  const auto c = gs::config::CaseFile::load(a.file, gs::case_schema(), a.overrides);
  const auto s = gs::set_up(c);
  fmt::print("{}: valid. {}; {}; {}\n", a.file, s.description, particle_counts(s.state->particles),
             s.scheme->summary());
  for (const auto& w : s.warnings) fmt::print("warning: {}\n", w);
  return 0;
}

// A TOML basic string: quotes, backslashes and line breaks escaped.
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string summary_toml(const gs::RunSummary& r, const gs::PressureScheme& scheme, int threads) {
  return fmt::format(
      "# What the run measured about itself.\nscheme = \"{}\"\n{}\nthreads = {}\nsteps = {}\nend_time = {:.9g}\n"
      "wall_seconds = {:.4f}\nparticles = {}\nparticle_steps_per_second = {:.6g}\nmax_density_variation = {:.6g}\n"
      "min_time_step = {:.6g}\nmax_time_step = {:.6g}\nneighbour_builds = {}\nbytes_per_particle = {}\n"
      "interrupted = {}\n",
      scheme.name(), scheme.summary_toml(), threads, r.steps, r.end_time, r.wall_seconds, r.particles,
      r.particle_steps_per_second, r.max_density_variation, r.min_dt, r.max_dt, r.neighbour_builds,
      r.bytes_per_particle, r.interrupted);
}

// Ranks the MPI launcher (Open MPI's or MPICH's mpirun) started this process among (1 without one).
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})  // Open MPI; MPICH's Hydra
    if (const char* size = std::getenv(name)) return std::max(1, std::atoi(size));
  return 1;
}

// Under mpirun every rank runs the whole particle simulation, and the pressure solve is shared
// (PETSc's DMDA); the ranks other than the first write nothing.
bool is_worker_rank(const gs::config::CaseFile& c) {
  const int ranks = launched_ranks();
  if (ranks == 1) return false;
  const gs::SchemeStyle& scheme = gs::scheme_style(c.string("numerics.scheme"));
  if (!scheme.shares_ranks || !scheme.shares_ranks(c))
    throw std::runtime_error(fmt::format(
        "started on {} MPI ranks: only numerics.scheme = \"isph\" with isph.linear_solver = \"petsc\" and the mesh "
        "pressure equation shares its work between ranks; run this case without mpirun",
        ranks));
  return scheme.rank() != 0;
}

// What `run` is asked to do: a case into a new folder, or the continuation of a run folder.
struct RunArgs {
  CaseArgs case_args;
  std::string out;
  int threads = 0;
  bool overwrite = false;
  std::string resume;  // run folder; empty: a new run
};

fs::path checkpoint_of(const fs::path& run_folder) { return run_folder / "checkpoint.h5"; }

// The case of a run to continue: its resolved.toml, which holds every parameter (its case.toml may
// include a file that cannot be found from the folder). Only what leaves the steps as they were may
// be overridden: the end time and the checkpoint interval.
gs::config::CaseFile resumed_case(const fs::path& dir, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    std::string key = o.substr(0, o.find('='));
    key.erase(key.find_last_not_of(" \t") + 1);
    key.erase(0, key.find_first_not_of(" \t"));
    if (key != "numerics.end_time" && key != "output.checkpoint_interval")
      throw std::invalid_argument(
          fmt::format("--resume: --set {} would change the run it continues; only numerics.end_time and "
                      "output.checkpoint_interval may be set",
                      key));
  }
  if (!fs::exists(checkpoint_of(dir)))
    throw std::runtime_error(
        fmt::format("{} holds no checkpoint.h5: the run stopped before its first checkpoint, or ran with "
                    "output.checkpoint_interval = 0",
                    dir.string()));
  return gs::config::CaseFile::load(dir / "resolved.toml", gs::case_schema(), overrides);
}

void set_up_runner(gs::Runner& runner, const gs::CaseSetup& s, const RunArgs& a) {
  runner.set_stability_limits(s.stability);
  if (!a.resume.empty()) runner.resume_from(checkpoint_of(a.resume));
}

// A rank other than the first: the same steps (the solves are collective), no output.
int run_worker(gs::CaseSetup& s, const RunArgs& a) {
  gs::io::Log quiet;
  quiet.silence();
  s.output.dir.clear();
  s.output.probes.clear();
  gs::Runner runner(*s.state, *s.scheme, s.output, quiet);
  set_up_runner(runner, s, a);
  runner.run(s.end_time, false);
  return 0;
}

int run_writer(const RunArgs& a, const gs::config::CaseFile& c, gs::CaseSetup& s);

int run(const RunArgs& a) {
  if (a.case_args.file.empty() == a.resume.empty())
    throw std::invalid_argument("run: give a case file, or --resume RUN to continue a run");
  const auto c = a.resume.empty()
                     ? gs::config::CaseFile::load(a.case_args.file, gs::case_schema(), a.case_args.overrides)
                     : resumed_case(a.resume, a.case_args.overrides);
  auto s = gs::set_up(c);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  try {
    if (is_worker_rank(c)) return run_worker(s, a);
    return run_writer(a, c, s);
  } catch (const std::exception& e) {
    if (launched_ranks() == 1) throw;
    // The other ranks wait in a collective solve: stop them all.
    std::cerr << "error: " << e.what() << '\n';
    if (const auto& scheme = gs::scheme_style(c.string("numerics.scheme")); scheme.abort_ranks) scheme.abort_ranks(1);
    throw;
  }
}

int run_writer(const RunArgs& a, const gs::config::CaseFile& c, gs::CaseSetup& s) {
  const int nthreads = omp_get_max_threads();
  fs::path dir;
  if (a.resume.empty()) {
    dir = gs::io::choose_run_folder(a.out, c.string("case.name"), a.overwrite);
    write_text(dir / "case.toml", c.text());
    write_text(dir / "resolved.toml", c.resolved_toml());
  } else {
    dir = a.resume;
    // resolved.toml takes a new end time, for a later resume (the snapshots from here on carry it too).
    if (!a.case_args.overrides.empty()) write_text(dir / "resolved.toml", c.resolved_toml());
  }

  gs::io::Log log;
  log.open(dir / "log.txt");
  if (a.resume.empty())
    log.line(fmt::format("gravelsph {}: case {} ({})", GRAVELSPH_VERSION, a.case_args.file, c.string("case.name")));
  else
    log.line(fmt::format("gravelsph {}: resuming {} ({})", GRAVELSPH_VERSION, dir.string(), c.string("case.name")));
  log.line(fmt::format("{}; {}", s.description, particle_counts(s.state->particles)));
  log.line(fmt::format("l0 = {:.4g} m, h = {:.4g} m, end time {:.4g} s, {} threads, output to {}",
                       s.state->discretisation.l0, s.state->discretisation.h, s.end_time, nthreads, dir.string()));
  for (const auto& w : s.warnings) log.line("warning: " + w);
  s.output.dir = dir;
  gs::Runner runner(*s.state, *s.scheme, s.output, log);
  for (auto& o : s.observers) runner.add_observer(std::move(o));
  set_up_runner(runner, s, a);
  gs::install_stop_handler();
  gs::RunSummary r;
  try {
    r = runner.run(s.end_time, isatty(fileno(stderr)) != 0);
  } catch (const std::exception& e) {
    log.line(fmt::format("error: {}", e.what()));
    write_text(dir / "summary.toml",
               fmt::format("# The run failed.\nfailed = true\nerror = {}\ntime = {:.9g}\nsteps = {}\n",
                           toml_string(e.what()), s.state->time, s.state->step));
    throw;
  }
  write_text(dir / "summary.toml", summary_toml(r, *s.scheme, nthreads));
  log.line(
      fmt::format("{} at t = {:.6g} s after {} steps in {:.1f} s: {:.3g} M particle-steps/s, dt {:.3g} to {:.3g} s",
                  r.interrupted ? "interrupted" : "finished", r.end_time, r.steps, r.wall_seconds,
                  r.particle_steps_per_second / 1e6, r.min_dt, r.max_dt));
  if (r.max_density_variation > 0.0)  // an incompressible scheme keeps rho0
    log.line(fmt::format("largest density variation |rho/rho0 - 1| = {:.3g} %", 100.0 * r.max_density_variation));
  if (r.max_density_variation > 0.05)
    log.line(
        fmt::format("warning: density varied by up to {:.3g} %, beyond the 1 % of a weakly compressible fluid: a "
                    "short peak at a wall impact is usual, a lasting one (diagnostics.csv) means c0 is too low; raise "
                    "wcsph.sound_speed_factor or wcsph.sound_speed",
                    100.0 * r.max_density_variation));
  const auto& t = runner.times();
  std::string where = "time per phase:";
  for (std::size_t p = 0; p < gs::phase_names.size(); ++p)
    if (t.seconds(static_cast<gs::Phase>(p)) > 0.0)
      where += fmt::format(" {} {:.1f} %,", gs::phase_names[p],
                           100.0 * t.seconds(static_cast<gs::Phase>(p)) / r.wall_seconds);
  where.pop_back();
  log.line(where);
  std::cout << dir.string() << std::endl;  // the one line on standard output: where the run is
  return r.interrupted ? 130 : 0;
}

int column(const CaseArgs& a, double discharge, const std::string& out, int cells) {
  const auto c = gs::config::CaseFile::load(a.file, gs::case_schema(), a.overrides);
  if (c.string("geometry.type") != "uniform_channel")
    throw gs::config::CaseError(
        {c.locate("geometry.type", "the column model needs geometry.type = 'uniform_channel'")});
  const auto bed = gs::bed_closures(c);
  auto in = gs::column_input(c, bed);
  in.cells = cells;
  const auto p = discharge > 0 ? gs::solve_column_for_discharge(in, discharge) : gs::solve_column(in);
  const fs::path file = out.empty() ? fs::path(c.string("case.name") + "_column.csv") : fs::path(out);
  gs::io::CsvWriter csv(
      file, {"z [m]", "u [m/s]", "dudz [1/s]", "porosity [-]", "mixing_length [m]", "stress [Pa]"},
      fmt::format("column model of {}: z_ws = {:.6g} m, q = {:.6g} m^2/s", a.file, p.z_ws, p.discharge));
  for (std::size_t i = 0; i < p.z.size(); ++i)
    csv.row({p.z[i], p.u[i], p.dudz[i], p.phi[i], p.mixing_length[i], p.stress[i]});
  const double u_star = std::sqrt(in.force * (p.z_ws - bed.z_c()));
  fmt::print(stderr,
             "column model: z_b = {:.4f} m, z_ws = {:.4f} m, q = {:.5f} m^2/s (Q = {:.2f} l/s over 0.9 m), "
             "surface velocity {:.4f} m/s, u* = {:.4f} m/s, {} cells, {} iterations\n",
             bed.z_b, p.z_ws, p.discharge, 1000 * 0.9 * p.discharge, p.u.back(), u_star, p.z.size(), p.iterations);
  std::cout << file.string() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gravelsph: SPH of turbulent open-channel flow over and within porous gravel beds"};
  app.require_subcommand(1);
  CaseArgs check_args;
  RunArgs run_args;
  auto* check_cmd = app.add_subcommand("check", "validate a case file without running it");
  add_case_args(check_cmd, check_args);
  auto* run_cmd = app.add_subcommand("run", "run a case, or continue a run from its checkpoint");
  auto* case_opt = run_cmd->add_option("CASE", run_args.case_args.file, "case file (TOML)")->check(CLI::ExistingFile);
  run_cmd->add_option("--set", run_args.case_args.overrides,
                      "override a case parameter: section.key=value (TOML value)");
  auto* out_opt =
      run_cmd->add_option("--out", run_args.out, "run folder (default runs/<case.name>, numbered if taken)");
  run_cmd->add_option("--threads", run_args.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  auto* overwrite_opt = run_cmd->add_flag("--overwrite", run_args.overwrite, "replace an existing run folder");
  run_cmd
      ->add_option("--resume", run_args.resume,
                   "continue the run in this folder from its checkpoint.h5, to its end time or a new one "
                   "(--set numerics.end_time=T)")
      ->check(CLI::ExistingDirectory)
      ->excludes(case_opt)
      ->excludes(out_opt)
      ->excludes(overwrite_opt);
  auto* params_cmd = app.add_subcommand("params", "print the reference of every case parameter (Markdown)");
  CaseArgs column_args;
  double discharge = 0.0;
  std::string column_out;
  int cells = 800;
  auto* column_cmd =
      app.add_subcommand("column", "solve the 1D column model of a uniform channel (steady double-averaged momentum)");
  add_case_args(column_cmd, column_args);
  column_cmd
      ->add_option("--discharge", discharge, "find the water surface that carries this discharge per unit width, m^2/s")
      ->check(CLI::PositiveNumber);
  column_cmd->add_option("--out", column_out, "CSV file of the profile (default <case.name>_column.csv)");
  column_cmd->add_option("--cells", cells, "grid cells between the bottom and the surface")
      ->check(CLI::Range(10, 1000000));
  gs::cli::AnalyseOptions analyse_options;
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
  gs::cli::StudyOptions study_options;
  auto* study_cmd = app.add_subcommand(
      "study", "run the variants of a study file as separate runs, analyse them and write one comparison report");
  study_cmd->add_option("STUDY", study_options.file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  study_cmd->add_option("--out", study_options.out, "study folder (default runs/<study.name>)");
  study_cmd->add_option("--jobs", study_options.jobs, "runs at once (default: the cores over the threads per run)")
      ->check(CLI::PositiveNumber);
  study_cmd->add_option("--threads", study_options.threads, "OpenMP threads of each run (default: the study file's)")
      ->check(CLI::PositiveNumber);
  study_cmd->add_option("--set", study_options.overrides,
                        "override a case parameter of every variant: section.key=value (TOML value)");
  study_cmd->add_option("--only", study_options.only,
                        "run only the variants whose names contain one of these texts (the table lists all)");
  CLI11_PARSE(app, argc, argv);

  try {
    if (*check_cmd) return check(check_args);
    if (*run_cmd) return run(run_args);
    if (*column_cmd) return column(column_args, discharge, column_out, cells);
    if (*analyse_cmd) return gs::cli::analyse(analyse_options);
    if (*report_cmd) return gs::cli::report(analyse_options);
    if (*study_cmd) return gs::cli::study(study_options);
    if (*params_cmd) {
      std::cout << gs::parameter_reference();
      return 0;
    }
  } catch (const gs::config::CaseError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_case;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_bad_case;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
