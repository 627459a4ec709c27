// The run loop stops a run that diverges, with the reason, instead of crawling on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/runner.hpp"

namespace {

// A scheme that moves time on by a step that shrinks by `factor` each step, and can report a
// non-finite state at a given step.
class ScriptedScheme final : public gs::PressureScheme {
 public:
  ScriptedScheme(double factor, long nonfinite_at) : factor_(factor), nonfinite_at_(nonfinite_at) {}
  std::string_view name() const override { return "scripted"; }
  void initialise(gs::SimState&, gs::StepContext&) override {}
  int stages() const override { return 1; }
  void forces(gs::SimState&, gs::StepContext&, int) override {}
  // A speed that makes the CFL limit dt_: cfl h / speed.
  double signal_speed(double) const override { return cfl_ * h_ / dt_; }
  double integrate(gs::SimState& s, gs::StepContext&, int, double) override {
    if (static_cast<long>(s.step) + 1 == nonfinite_at_) s.particles.u[0] = std::numeric_limits<double>::infinity();
    dt_ *= factor_;
    return 0.0;
  }
  std::string summary() const override { return ""; }
  std::string summary_toml() const override { return ""; }
  std::size_t bytes() const override { return 0; }

 private:
  double dt_ = 1e-3, factor_;
  long nonfinite_at_;
  double cfl_ = gs::TimeStepRule{}.cfl, h_ = 0.012;
};

std::string run_error(ScriptedScheme scheme) {
  gs::ParticleSet ps;
  ps.add(gs::Kind::Fluid, 0.0, 0.0, 1.0, 1000.0);
  gs::SimState state(std::move(ps), gs::Domain{}, gs::FluidProperties{}, gs::Discretisation{0.01, 0.012}, 0.1);
  gs::io::Log log;
  gs::Runner runner(state, scheme, gs::OutputPlan{}, log);
  try {
    runner.run(1.0, false);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Runner, StopsWhenTheTimeStepCollapses) {
  const std::string e = run_error(ScriptedScheme(0.5, -1));  // dt halves every step: 1e-3 of it after 10 steps
  EXPECT_NE(e.find("the time step fell"), std::string::npos) << e;
}

TEST(Runner, StopsWhenTheStateIsNotFinite) {
  const std::string e = run_error(ScriptedScheme(1.0, 5));
  EXPECT_NE(e.find("non-finite velocity"), std::string::npos) << e;
}

TEST(Runner, RunsToTheEndWithASteadyStep) { EXPECT_EQ(run_error(ScriptedScheme(1.0, -1)), ""); }

namespace {

// A column of 10 fluid particles at rest at z = 0.01 ... 0.1 m under gravity, whose scheme lifts every
// particle by `lift` per step (energy from nowhere) and moves time on by 1 ms.
class LiftingScheme final : public gs::PressureScheme {
 public:
  explicit LiftingScheme(double lift) : lift_(lift) {}
  std::string_view name() const override { return "lifting"; }
  void initialise(gs::SimState&, gs::StepContext&) override {}
  int stages() const override { return 1; }
  void forces(gs::SimState&, gs::StepContext&, int) override {}
  double signal_speed(double) const override { return 0.0; }
  double integrate(gs::SimState& s, gs::StepContext&, int, double) override {
    for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.z[i] += lift_;
    return lift_;
  }
  std::string summary() const override { return ""; }
  std::string summary_toml() const override { return ""; }
  std::size_t bytes() const override { return 0; }

 private:
  double lift_;
};

struct EnergyStop {
  std::string message;
  std::uint64_t step = 0;
};

EnergyStop lift_until_stopped(double lift, gs::Domain domain) {
  gs::ParticleSet ps;
  for (int j = 1; j <= 10; ++j) ps.add(gs::Kind::Fluid, 0.0, 0.01 * j, 0.1, 1000.0);
  gs::SimState state(std::move(ps), domain, gs::FluidProperties{}, gs::Discretisation{0.01, 0.012}, 0.1);
  state.time_step.dt_max = 1e-3;
  LiftingScheme scheme(lift);
  gs::io::Log log;
  gs::Runner runner(state, scheme, gs::OutputPlan{}, log);
  gs::StabilityLimits limits;
  limits.max_energy_growth = 0.1;
  runner.set_stability_limits(limits);
  EnergyStop stop;
  try {
    runner.run(0.1, false);
  } catch (const std::runtime_error& e) {
    stop.message = e.what();
  }
  stop.step = state.step;
  return stop;
}

}  // namespace

// The column's energy above its lowest particle is sum m g (z - 0.01 m) = 0.1 * 9.81 * 0.45 J/m; lifting
// it by 1 mm a step adds 0.1 * 9.81 * 10 * 1 mm = 2.2 % of that, so the limit of 10 % falls in step 5.
TEST(Runner, StopsTheStepAClosedTankHasGainedEnergyBeyondTheLimit) {
  const EnergyStop stop = lift_until_stopped(1e-3, gs::Domain{});
  EXPECT_NE(stop.message.find("mechanical energy of the closed tank rose"), std::string::npos) << stop.message;
  EXPECT_NE(stop.message.find("the fastest is fluid particle"), std::string::npos) << stop.message;
  EXPECT_EQ(stop.step, 5u) << stop.message;
}

// A periodic channel (driven by its body force) or an open one may gain energy: not checked.
TEST(Runner, LeavesTheEnergyOfAPeriodicDomainUnchecked) {
  gs::Domain periodic;
  periodic.periodic_x = true;
  periodic.x_min = -0.05;
  periodic.x_max = 0.05;
  EXPECT_EQ(lift_until_stopped(1e-3, periodic).message, "");
}
