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
