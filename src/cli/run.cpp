// `gravelsph check CASE` and `gravelsph run`: a case set up, into a locked run folder that lists what
// the run writes, or the continuation of a run from its newest good checkpoint.
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "case/case_schema.hpp"
#include "case/expand.hpp"
#include "case/resume.hpp"
#include "case/setup.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "config/case_file.hpp"
#include "io/checkpoint.hpp"
#include "io/counted.hpp"
#include "io/output_file.hpp"
#include "io/run_folder.hpp"
#include "sim/styles.hpp"

namespace gs::cli {

namespace {

namespace fs = std::filesystem;

std::string particle_counts(const ParticleSet& ps) {
  return fmt::format("{} ({} fluid, {} wall)", io::counted(ps.size(), "particle"), ps.count(Kind::Fluid),
                     ps.count(Kind::Wall));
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

std::string summary_toml(const RunSummary& r, const PressureScheme& scheme, int threads) {
  return fmt::format(
      "# What the run measured about itself.\nscheme = \"{}\"\n{}\nthreads = {}\nsteps = {}\nend_time = {:.9g}\n"
      "wall_seconds = {:.4f}\nparticles = {}\nparticle_steps_per_second = {:.6g}\nmax_density_variation = {:.6g}\n"
      "max_wall_density_variation = {:.6g}\nmin_time_step = {:.6g}\nmax_time_step = {:.6g}\n"
      "neighbour_builds = {}\nbytes_per_particle = {}\ninterrupted = {}\n",
      scheme.name(), scheme.summary_toml(), threads, r.steps, r.end_time, r.wall_seconds, r.particles,
      r.particle_steps_per_second, r.max_density_variation, r.max_wall_density_variation, r.min_dt, r.max_dt,
      r.neighbour_builds, r.bytes_per_particle, r.interrupted);
}

// Ranks the MPI launcher (Open MPI's or MPICH's mpirun) started this process among (1 without one).
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})  // Open MPI; MPICH's Hydra
    if (const char* size = std::getenv(name)) return std::max(1, std::atoi(size));
  return 1;
}

// Under mpirun every rank runs the whole particle simulation, and the pressure solve is shared
// (PETSc's DMDA); the ranks other than the first write nothing.
bool is_worker_rank(const config::CaseFile& c) {
  const int ranks = launched_ranks();
  if (ranks == 1) return false;
  const SchemeStyle& scheme = scheme_style(c.string("numerics.scheme"));
  if (!scheme.shares_ranks || !scheme.shares_ranks(c))
    throw std::invalid_argument(fmt::format(
        "started on {} MPI ranks: only numerics.scheme = \"isph\" with isph.linear_solver = \"petsc\" and the mesh "
        "pressure equation shares its work between ranks; run this case without mpirun",
        ranks));
  return scheme.rank() != 0;
}

// A rank other than the first: the same steps (the solves are collective), no output. It resumes from
// the checkpoint the first rank chooses, which choose_checkpoint() finds the same from every rank.
int run_worker(CaseSetup& s, const RunArgs& a, const config::CaseFile& c) {
  io::Log quiet;
  quiet.silence();
  s.output.dir.clear();
  s.output.probes.clear();
  Runner runner(*s.state, *s.scheme, s.output, quiet);
  runner.set_stability_limits(s.stability);
  if (!a.resume.empty()) runner.resume_from(choose_checkpoint(a.resume, c).checkpoint);
  runner.run(s.end_time, false);
  return exit_success;
}

// After a write failed: the checkpoint the run can go on from once the disk has room, if any.
std::string what_is_kept(const fs::path& dir) {
  const fs::path checkpoint = dir / "checkpoint.h5";
  try {
    if (fs::exists(checkpoint))
      return fmt::format("; {} keeps the state at t = {:.6g} s, from which `gravelsph run --resume {}` continues",
                         checkpoint.string(), io::CheckpointReader(checkpoint).section("state").real("time"),
                         dir.string());
  } catch (const std::exception&) {
    // an unreadable checkpoint: the resume will say so
  }
  return fmt::format("; {} holds no checkpoint to continue from", dir.string());
}

// A resume that falls back from a damaged checkpoint.h5 keeps it aside, as checkpoint.rejected.h5, so
// that the checkpoints the run writes next never replace the good one it resumes from.
void set_aside_rejected(const fs::path& dir, const ResumePoint& point, io::Log& log) {
  for (const auto& why : point.passed_over) log.line("warning: checkpoint passed over: " + why);
  const fs::path newest = dir / "checkpoint.h5";
  if (point.checkpoint == newest) return;
  if (fs::exists(newest)) {
    io::rename_file(newest, dir / "checkpoint.rejected.h5");
    log.line(fmt::format("warning: {} is kept as checkpoint.rejected.h5; resuming from {}, one checkpoint earlier",
                         newest.string(), point.checkpoint.filename().string()));
  } else {
    log.line(fmt::format("warning: resuming from {}", point.checkpoint.string()));
  }
}

int run_writer(const RunArgs& a, const config::CaseFile& c, CaseSetup& s) {
  const int nthreads = omp_get_max_threads();
  io::RunFolder folder = a.resume.empty() ? io::create_run_folder(a.out, c.string("case.name"), a.overwrite)
                                          : io::lock_run_folder(a.resume);
  const fs::path dir = folder.dir;
  ResumePoint point;
  if (a.resume.empty()) {
    io::replace_file(dir / "case.toml", c.text());
    io::replace_file(dir / "resolved.toml", c.resolved_toml());
  } else {
    point = choose_checkpoint(dir, c);
    // resolved.toml takes a new end time, for a later resume (the snapshots from here on carry it too).
    if (!a.case_args.overrides.empty()) io::replace_file(dir / "resolved.toml", c.resolved_toml());
  }
  io::record_case_in_checkpoints(c.resolved_toml());

  io::Log log;
  log.open(dir / "log.txt");
  if (a.resume.empty())
    log.line(fmt::format("{}: case {} ({})", version_text(), a.case_args.file, c.string("case.name")));
  else
    log.line(fmt::format("{}: resuming {} ({})", version_text(), dir.string(), c.string("case.name")));
  log.line(fmt::format("{}; {}", s.description, particle_counts(s.state->particles)));
  log.line(fmt::format("l0 = {:.4g} m, h = {:.4g} m, end time {:.4g} s, {}, output to {}", s.state->discretisation.l0,
                       s.state->discretisation.h, s.end_time, io::counted(nthreads, "thread"), dir.string()));
  for (const auto& w : s.warnings) log.line("warning: " + w);
  if (!a.resume.empty()) set_aside_rejected(dir, point, log);
  s.output.dir = dir;
  Runner runner(*s.state, *s.scheme, s.output, log);
  for (auto& o : s.observers) runner.add_observer(std::move(o));
  runner.set_stability_limits(s.stability);
  if (!a.resume.empty()) runner.resume_from(point.checkpoint);
  install_stop_handler();
  RunSummary r;
  try {
    r = runner.run(s.end_time, isatty(fileno(stderr)) != 0);
  } catch (const std::exception& e) {
    // The failure itself may be the disk's: what follows is written if it can be, and the message
    // that reaches the user is the first failure's.
    std::string message = e.what();
    if (dynamic_cast<const io::WriteFailed*>(&e)) message += what_is_kept(dir);
    try {
      log.record("error: " + message);  // standard error gets it from main()
    } catch (const std::exception&) {
      // the log cannot take it: standard error has it
    }
    try {
      io::replace_file(dir / "summary.toml",
                       fmt::format("# The run failed.\nfailed = true\nerror = {}\ntime = {:.9g}\nsteps = {}\n",
                                   toml_string(message), s.state->time, s.state->step));
    } catch (const std::exception& also) {
      message += fmt::format(" (and summary.toml could not be written: {})", also.what());
    }
    throw RunFailed(message);
  }
  try {
    io::replace_file(dir / "summary.toml", summary_toml(r, *s.scheme, nthreads));
    log.line(
        fmt::format("{} at t = {:.6g} s after {} steps in {:.1f} s: {:.3g} M particle-steps/s, dt {:.3g} to {:.3g} s",
                    r.interrupted ? "interrupted" : "finished", r.end_time, r.steps, r.wall_seconds,
                    r.particle_steps_per_second / 1e6, r.min_dt, r.max_dt));
    if (r.max_density_variation > 0.0)  // an incompressible scheme keeps rho0
      log.line(fmt::format("largest density variation |rho/rho0 - 1| = {:.3g} % (fluid), {:.3g} % (walls)",
                           100.0 * r.max_density_variation, 100.0 * r.max_wall_density_variation));
    if (r.max_density_variation > 0.05)
      log.line(fmt::format(
          "warning: density varied by up to {:.3g} %, beyond the 1 % of a weakly compressible fluid: a short peak at "
          "a wall impact is usual, a lasting one (diagnostics.csv) means c0 is too low; raise "
          "wcsph.sound_speed_factor or wcsph.sound_speed",
          100.0 * r.max_density_variation));
    const auto& t = runner.times();
    std::string where = "time per phase:";
    for (std::size_t p = 0; p < phase_names.size(); ++p)
      if (t.seconds(static_cast<Phase>(p)) > 0.0)
        where +=
            fmt::format(" {} {:.1f} %,", phase_names[p], 100.0 * t.seconds(static_cast<Phase>(p)) / r.wall_seconds);
    where.pop_back();
    log.line(where);
  } catch (const std::exception& e) {
    throw RunFailed(e.what());
  }
  std::cout << dir.string() << std::endl;  // the one line on standard output: where the run is
  return r.interrupted ? exit_interrupted : exit_success;
}

}  // namespace

namespace {

// Wall seconds per particle-step of the case on this machine, from steps run in memory: up to 30 steps
// or 1.5 s of warm-up (the first steps build the neighbour list, allocate and touch the memory, and run
// several times slower), then up to 30 steps or 2 s timed.
double seconds_per_particle_step(CaseSetup& s, int* timed_steps) {
  using clock = std::chrono::steady_clock;
  auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  StepDriver driver(*s.scheme);
  driver.initialise(*s.state);
  const auto warm = clock::now();
  for (int k = 0; k < 30 && since(warm) < 1.5 && s.state->time < s.end_time; ++k) driver.step(*s.state);
  const auto t0 = clock::now();
  double particle_steps = 0.0;
  int steps = 0;
  while (steps < 30 && since(t0) < 2.0 && s.state->time < s.end_time) {
    driver.step(*s.state);
    particle_steps += static_cast<double>(s.state->particles.size());
    ++steps;
  }
  *timed_steps = steps;
  return particle_steps > 0.0 ? since(t0) / particle_steps : 0.0;
}

std::string duration(double seconds) {
  if (seconds < 120.0) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200.0) return fmt::format("{:.0f} min", seconds / 60.0);
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

}  // namespace

int check(const CheckArgs& args) {
  const CaseArgs& a = args.case_args;
  const auto c = config::CaseFile::load(a.file, case_schema(), a.overrides);
  auto s = set_up(c);
  if (args.expand) {
    fmt::print("{}", expanded_case(c));
    return exit_success;
  }
  fmt::print("{}: valid. {}; {}; {}\n", a.file, s.description, particle_counts(s.state->particles),
             s.scheme->summary());
  const RunCost cost = s.cost;
  int timed = 0;
  const double per_particle_step = seconds_per_particle_step(s, &timed);
  const int threads = omp_get_max_threads();
  fmt::print("cost: about {:.3g} steps of {:.3g} s to t = {:.6g} s ({}), {} particles", cost.steps, cost.first_dt,
             s.end_time, cost.limit, cost.particles);
  if (timed > 0)
    fmt::print("; about {} on {} thread{} at the speed of {} step{} timed now (more on a busy machine)",
               duration(per_particle_step * cost.steps * static_cast<double>(cost.particles)), threads,
               threads == 1 ? "" : "s", timed, timed == 1 ? "" : "s");
  fmt::print("\n");
  for (const auto& w : s.warnings) fmt::print("warning: {}\n", w);
  return exit_success;
}

int run(const RunArgs& a) {
  if (a.case_args.file.empty() == a.resume.empty())
    throw std::invalid_argument("run: give a case file, or --resume RUN to continue a run");
  if (a.threads == 0)
    if (const std::string problem = threads_problem(omp_get_max_threads()); !problem.empty())
      throw std::invalid_argument("OMP_NUM_THREADS: " + problem);
  const auto c = a.resume.empty() ? config::CaseFile::load(a.case_args.file, case_schema(), a.case_args.overrides)
                                  : resumed_case(a.resume, a.case_args.overrides);
  auto s = set_up(c);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  try {
    if (is_worker_rank(c)) return run_worker(s, a, c);
    return run_writer(a, c, s);
  } catch (const std::exception& e) {
    if (launched_ranks() == 1) throw;
    // The other ranks wait in a collective solve: stop them all.
    std::cerr << "error: " << e.what() << '\n';
    if (const SchemeStyle& scheme = scheme_style(c.string("numerics.scheme")); scheme.abort_ranks)
      scheme.abort_ranks(exit_run_error);
    throw;
  }
}

}  // namespace gs::cli
