#pragma once
// Runs a case file of cases/ in memory (no output folder) for the verification tests.
#include <functional>
#include <string>
#include <vector>

#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "config/case_file.hpp"

namespace gs::testing {

inline std::string case_path(const std::string& name) { return std::string(GRAVELSPH_SOURCE_DIR) + "/cases/" + name; }

struct CaseRun {
  CaseSetup setup;
  RunSummary summary;
};

// Loads cases/<name> with the overrides, calls `observe` with the state and the step driver (its
// fields: StepDriver::snapshot_fields) at every diagnostics time, runs to the end.
inline CaseRun run_case(const std::string& name, const std::vector<std::string>& overrides,
                        std::function<void(const SimState&, StepDriver&)> observe) {
  const auto c = config::CaseFile::load(case_path(name), case_schema(), overrides);
  CaseRun r{set_up(c), {}};
  io::Log log;
  OutputPlan plan = r.setup.output;
  plan.dir.clear();
  plan.probes.clear();
  Runner runner(*r.setup.state, *r.setup.scheme, plan, log);
  runner.add_observer({"",
                       {},
                       [&](const SimState& s) {
                         observe(s, runner.driver());
                         return std::vector<double>{};
                       },
                       {}});
  r.summary = runner.run(r.setup.end_time, false);
  return r;
}

// The same for observers of the state alone.
inline CaseRun run_case(const std::string& name, const std::vector<std::string>& overrides,
                        std::function<void(const SimState&)> observe) {
  return run_case(name, overrides, [&](const SimState& s, StepDriver&) { observe(s); });
}

}  // namespace gs::testing
