// Checkpoints and the stops of an unstable run: a checkpoint restores the particles with their ids,
// the neighbour list and the fixes exactly; a failed write leaves the previous checkpoint as it was;
// the continued CSV series and snapshot index drop what followed the checkpoint; an unstable step
// stops the run with a message that names the step, the particle and the quantity, and writes no
// checkpoint of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fixes/imaginary_wall_outflow.hpp"
#include "fixes/porous_inflow.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/snapshot_writer.hpp"
#include "sim/runner.hpp"
#include "sim/state_checkpoint.hpp"

namespace {

namespace fs = std::filesystem;

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / fs::path("gravelsph_checkpoint_XXXXXX")) {
    std::string name = path_.string();
    if (!mkdtemp(name.data())) throw std::runtime_error("mkdtemp failed");
    path_ = name;
  }
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// A small channel: inflow dummies upstream of X_in = 0, fluid from 0 to 0.3 m over a wall row, an
// outlet at 0.25 m with a controlled wall; the particles carry distinct values so that a mix-up shows.
struct Channel {
  std::unique_ptr<gs::SimState> state;
  const gs::PorousInflow* inflow;
  const gs::ImaginaryWallOutflow* outflow;
  gs::SimState* operator->() const { return state.get(); }
  gs::SimState& operator*() const { return *state; }
};

Channel channel() {
  gs::ParticleSet ps;
  for (int i = 0; i < 30; ++i) ps.add(gs::Kind::Wall, (i + 0.5) * l0, 0.0, rho0 * l0 * l0, rho0);
  for (int k = 0; k < 3; ++k)
    for (int j = 1; j <= 8; ++j) ps.add(gs::Kind::Inflow, -(k + 0.5) * l0, j * l0, rho0 * l0 * l0, rho0, 0.75);
  for (int i = 0; i < 30; ++i)
    for (int j = 1; j <= 8; ++j) {
      ps.add(gs::Kind::Fluid, (i + 0.5) * l0, j * l0, rho0 * l0 * l0 * (1.0 + 1e-3 * i), rho0 + 0.1 * j, 0.9);
      ps.u.back() = 0.01 * i;
      ps.w.back() = -0.001 * j;
      ps.p.back() = 9.81 * rho0 * (0.085 - j * l0);
    }
  auto s = std::make_unique<gs::SimState>(std::move(ps), gs::Domain{}, gs::FluidProperties{}, gs::Discretisation{l0, h},
                                          0.1);
  const auto& inflow = s->fixes.add(std::make_unique<gs::PorousInflow>(gs::InflowSpec{0.0, l0, 3, 0.2, 0.0}));
  gs::OutflowSpec out{0.25, 0.0, 0.08, l0, 3, gs::OutflowControl{}};
  out.control->x_l = 0.05;
  out.control->x_m = 0.1;
  out.control->x_r = 0.15;
  out.control->interval = 0.5;
  const auto& outflow = s->fixes.add(std::make_unique<gs::ImaginaryWallOutflow>(out));
  s->fixes.setup(*s);
  return {std::move(s), &inflow, &outflow};
}

// Moves a channel on as steps would: the dummies cross X_in, fluid passes the outlet, the list is
// rebuilt (the fixes convert, add and remove particles) and the wall is adjusted.
void advance(gs::SimState& s, double dx) {
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] != gs::Kind::Wall) s.particles.x[i] += dx;
  s.neighbours.add_displacement(dx);
  s.time += 0.5;
  ++s.step;
  gs::rebuild_neighbours_if_needed(s);
  s.fixes.end_of_step(s);
}

void expect_same_particles(const gs::ParticleSet& a, const gs::ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto field : {&gs::ParticleSet::x, &gs::ParticleSet::z, &gs::ParticleSet::u, &gs::ParticleSet::w,
                           &gs::ParticleSet::rho, &gs::ParticleSet::p, &gs::ParticleSet::m, &gs::ParticleSet::phi})
    EXPECT_EQ(a.*field, b.*field);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.next_id, b.next_id);
}

void expect_same_fixes(const Channel& a, const Channel& b) {
  const auto &ia = *a.inflow, &ib = *b.inflow;
  EXPECT_EQ(ia.mass_in(), ib.mass_in());
  EXPECT_EQ(ia.particles_in(), ib.particles_in());
  EXPECT_EQ(ia.mass_back(), ib.mass_back());
  EXPECT_EQ(ia.particles_back(), ib.particles_back());
  const auto &oa = *a.outflow, &ob = *b.outflow;
  EXPECT_EQ(oa.wall_height(), ob.wall_height());
  EXPECT_EQ(oa.mass_out(), ob.mass_out());
  EXPECT_EQ(oa.particles_out(), ob.particles_out());
  EXPECT_EQ(oa.frozen(), ob.frozen());
  EXPECT_EQ(oa.frozen_at(), ob.frozen_at());
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(oa.surface()[k] == ob.surface()[k] || (std::isnan(oa.surface()[k]) && std::isnan(ob.surface()[k])));
}

void save(const fs::path& file, const gs::SimState& s) {
  gs::io::write_checkpoint(file, [&](gs::io::CheckpointWriter& w) {
    gs::io::CheckpointWriter state = w.section("state");
    gs::save_state(state, s);
  });
}

}  // namespace

TEST(Checkpoint, RestoresTheParticlesTheNeighbourListAndTheFixesExactly) {
  TempDir dir;
  auto a = channel();
  a->neighbours.build(a->particles, a->domain);
  for (int k = 0; k < 3; ++k) advance(*a, 0.7 * l0);
  a->neighbours.add_displacement(0.1 * l0);  // part way to the next build
  const auto& inflow = *a.inflow;
  const auto& outflow = *a.outflow;
  ASSERT_GT(inflow.particles_in(), 0u) << "the test should convert dummies";
  ASSERT_GT(outflow.particles_out(), 0u) << "the test should remove particles";
  ASSERT_NE(outflow.wall_height(), 0.08) << "the test should adjust the wall";
  save(dir.path() / "checkpoint.h5", *a);

  auto b = channel();  // as set-up builds it, before the checkpoint overwrites it
  gs::load_state(gs::io::CheckpointReader(dir.path() / "checkpoint.h5").section("state"), *b);
  EXPECT_EQ(b->time, a->time);
  EXPECT_EQ(b->step, a->step);
  expect_same_particles(a->particles, b->particles);
  expect_same_fixes(a, b);
  EXPECT_EQ(b->neighbours.offsets(), a->neighbours.offsets());
  EXPECT_EQ(b->neighbours.partners(), a->neighbours.partners());
  EXPECT_EQ(b->neighbours.block_begin(), a->neighbours.block_begin());
  EXPECT_EQ(b->neighbours.builds(), a->neighbours.builds());
  EXPECT_EQ(b->neighbours.needs_rebuild(), a->neighbours.needs_rebuild());

  // Both go on alike: the next build, conversions, removals and wall adjustment.
  for (int k = 0; k < 2; ++k) {
    advance(*a, 0.7 * l0);
    advance(*b, 0.7 * l0);
  }
  expect_same_particles(a->particles, b->particles);
  expect_same_fixes(a, b);
  EXPECT_EQ(b->neighbours.partners(), a->neighbours.partners());
}

TEST(Checkpoint, ANeighbourListOfOtherParticlesIsRefusedSayingWhy) {
  TempDir dir;
  auto a = channel();
  a->neighbours.build(a->particles, a->domain);
  save(dir.path() / "checkpoint.h5", *a);
  gs::ParticleSet fewer;  // all but the last particle
  const auto& ps = a->particles;
  for (std::size_t i = 0; i + 1 < ps.size(); ++i) fewer.add(ps.kind[i], ps.x[i], ps.z[i], ps.m[i], ps.rho[i], ps.phi[i]);
  gs::NeighbourList list = a->neighbours;
  const gs::io::CheckpointReader r(dir.path() / "checkpoint.h5");
  try {
    list.load(r.section("state").section("neighbours"), fewer, a->domain);
    FAIL() << "a list of " << ps.size() << " particles was taken for " << fewer.size();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("neighbour list is not of its " + std::to_string(fewer.size()) +
                                         " particles: its cells do not hold them"),
              std::string::npos)
        << e.what();
  }
}

TEST(Checkpoint, KeepsTheParticleIdsAndGivesTheSameNewOnes) {
  TempDir dir;
  auto a = channel();
  a->neighbours.build(a->particles, a->domain);
  for (int k = 0; k < 3; ++k) advance(*a, 0.7 * l0);
  ASSERT_GT(a.inflow->particles_in(), 0u) << "the test should add dummies";
  save(dir.path() / "checkpoint.h5", *a);
  auto b = channel();
  ASSERT_NE(b->particles.next_id, a->particles.next_id);
  gs::load_state(gs::io::CheckpointReader(dir.path() / "checkpoint.h5").section("state"), *b);
  EXPECT_EQ(b->particles.id, a->particles.id);
  EXPECT_EQ(b->particles.next_id, a->particles.next_id);
  // The dummies added after the resume get the ids the uninterrupted run gives them.
  advance(*a, 0.7 * l0);
  advance(*b, 0.7 * l0);
  EXPECT_EQ(b->particles.id, a->particles.id);
}

TEST(Checkpoint, AFailedWriteLeavesThePreviousCheckpointIntact) {
  TempDir dir;
  const fs::path file = dir.path() / "checkpoint.h5";
  gs::io::write_checkpoint(file, [](gs::io::CheckpointWriter& w) { w.real("time", 1.0); });
  EXPECT_THROW(gs::io::write_checkpoint(file,
                                        [](gs::io::CheckpointWriter& w) {
                                          w.real("time", 2.0);
                                          throw std::runtime_error("disk full");
                                        }),
               std::runtime_error);
  EXPECT_THROW(gs::io::write_checkpoint(file,
                                        [](gs::io::CheckpointWriter& w) {
                                          w.real("time", 3.0);
                                          w.real("time", 3.0);  // HDF5 refuses a second entry of one name
                                        }),
               std::runtime_error);
  EXPECT_EQ(gs::io::CheckpointReader(file).real("time"), 1.0);
  EXPECT_FALSE(fs::exists(dir.path() / "checkpoint.h5.tmp"));
}

TEST(Checkpoint, ReadingAMissingEntryNamesTheFileAndTheEntry) {
  TempDir dir;
  const fs::path file = dir.path() / "checkpoint.h5";
  gs::io::write_checkpoint(file, [](gs::io::CheckpointWriter& w) {
    gs::io::CheckpointWriter part = w.section("part");
    part.reals("values", std::vector<double>{1.0, 2.0});
  });
  const gs::io::CheckpointReader r(file);
  EXPECT_EQ(r.section("part").reals("values"), (std::vector<double>{1.0, 2.0}));
  try {
    (void)r.section("part").real("other");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("part/other"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("checkpoint.h5"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, AContinuedSeriesDropsTheRowsAfterTheCheckpoint) {
  TempDir dir;
  const fs::path file = dir.path() / "series.csv";
  const std::vector<std::string> header{"time [s]", "value"};
  {
    gs::io::CsvWriter w(file, header, "a comment");
    for (int k = 0; k < 5; ++k) w.row({0.1 * k, 1.0 * k});
  }
  std::ofstream(file, std::ios::app) << "0.5,5.0";  // a row cut short by a kill
  {
    auto w = gs::io::CsvWriter::continued(file, header, 3);
    w.row({0.3, 30.0});
  }
  EXPECT_EQ(read(file), "# a comment\ntime [s],value\n0,0\n0.1,1\n0.2,2\n0.3,30\n");
  EXPECT_THROW(gs::io::CsvWriter::continued(file, {"time [s]", "other"}, 1), std::runtime_error);
  EXPECT_THROW(gs::io::CsvWriter::continued(file, header, 10), std::runtime_error);
}

TEST(Checkpoint, AContinuedSnapshotSeriesKeepsItsIndexAndNumbering) {
  TempDir dir;
  const std::vector<double> x{0.0, 1.0}, z{0.0, 0.0};
  auto snap = [&](double t) {
    gs::io::Snapshot s;
    s.time = t;
    s.x = x;
    s.z = z;
    return s;
  };
  {
    gs::io::SnapshotWriter w(dir.path(), "case");
    for (int k = 0; k < 4; ++k) w.write(snap(0.1 * k));
  }
  gs::io::SnapshotWriter w(dir.path(), "case");
  w.resume(2);
  EXPECT_FALSE(fs::exists(dir.path() / "particles_000002.h5"));
  EXPECT_FALSE(fs::exists(dir.path() / "particles_000003.h5"));
  EXPECT_EQ(w.write(snap(0.25)).filename(), "particles_000002.h5");
  const auto listed = gs::io::list_snapshots(dir.path() / "particles.xdmf");
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_EQ(listed[1].first, 0.1);
  EXPECT_EQ(listed[2].first, 0.25);
  EXPECT_THROW(gs::io::SnapshotWriter(dir.path(), "case").resume(5), std::runtime_error);
}

namespace {

// Moves one fluid particle on at a steady step, and spoils the state at step `bad_step`.
class SpoilingScheme final : public gs::PressureScheme {
 public:
  enum class Spoil { Velocity, Position, Density };
  SpoilingScheme(Spoil spoil, std::uint64_t bad_step) : spoil_(spoil), bad_step_(bad_step) {}
  std::string_view name() const override { return "spoiling"; }
  void initialise(gs::SimState&, gs::StepContext&) override {}
  int stages() const override { return 1; }
  void forces(gs::SimState&, gs::StepContext&, int) override {}
  double signal_speed(double) const override { return 0.0; }
  double integrate(gs::SimState& s, gs::StepContext&, int, double) override {
    auto& ps = s.particles;
    ps.x[1] += 1e-4;
    if (s.step + 1 == bad_step_) {
      if (spoil_ == Spoil::Velocity) ps.w[1] = std::numeric_limits<double>::quiet_NaN();
      if (spoil_ == Spoil::Position) ps.x[1] = 100.0;
      if (spoil_ == Spoil::Density) ps.rho[1] = 1.3 * rho0;
    }
    return 1e-4;
  }
  std::string summary() const override { return ""; }
  std::string summary_toml() const override { return ""; }
  std::size_t bytes() const override { return 0; }

 private:
  Spoil spoil_;
  std::uint64_t bad_step_;
};

struct Stop {
  std::string message;
  std::uint64_t checkpoint_step = 0;  // of the last checkpoint written
};

// Runs two particles (a wall and a fluid one) with a checkpoint after every step, until the scheme
// spoils the state.
Stop run_until_unstable(SpoilingScheme::Spoil spoil) {
  TempDir dir;
  gs::ParticleSet ps;
  ps.add(gs::Kind::Wall, 0.0, 0.0, 0.1, rho0);
  ps.add(gs::Kind::Fluid, 0.01, 0.01, 0.1, rho0);
  gs::SimState state(std::move(ps), gs::Domain{}, gs::FluidProperties{}, gs::Discretisation{l0, h}, 0.1);
  state.time_step.dt_max = 1e-3;
  SpoilingScheme scheme(spoil, 7);
  gs::OutputPlan plan;
  plan.dir = dir.path();
  plan.checkpoint_interval = 1e-9;
  gs::io::Log log;
  gs::Runner runner(state, scheme, plan, log);
  runner.set_stability_limits({0.2});
  Stop stop;
  try {
    runner.run(1.0, false);
  } catch (const std::runtime_error& e) {
    stop.message = e.what();
  }
  stop.checkpoint_step = gs::io::CheckpointReader(dir.path() / "checkpoint.h5").section("state").count("step");
  return stop;
}

void expect_names(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << part << " in: " << message;
}

}  // namespace

TEST(Checkpoint, ANonFiniteVelocityStopsTheRunNamingStepParticleAndQuantity) {
  const Stop stop = run_until_unstable(SpoilingScheme::Spoil::Velocity);
  expect_names(stop.message, {"step 7", "fluid particle 1", "non-finite velocity", "last snapshot for diagnosis",
                              "checkpoint.h5 keeps the last good state (step 6"});
  EXPECT_EQ(stop.checkpoint_step, 6u) << "the checkpoint keeps the last good state";
}

TEST(Checkpoint, AParticleFarOutsideTheDomainStopsTheRun) {
  const Stop stop = run_until_unstable(SpoilingScheme::Spoil::Position);
  expect_names(stop.message, {"step 7", "fluid particle 1", "(x, z) = (100, 0.01)", "left the domain"});
  EXPECT_EQ(stop.checkpoint_step, 6u);
}

TEST(Checkpoint, ADensityVariationBeyondTheLimitStopsTheRun) {
  const Stop stop = run_until_unstable(SpoilingScheme::Spoil::Density);
  expect_names(stop.message, {"step 7", "fluid particle 1", "density variation", "0.3", "max_density_variation"});
  EXPECT_EQ(stop.checkpoint_step, 6u);
}
