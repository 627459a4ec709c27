#pragma once
// From a validated case file to everything a run needs: the state, the pressure scheme,
// the output plan and the case's observers.
#include <memory>
#include <string>
#include <vector>

#include "case/run_cost.hpp"
#include "closures/bed_closures.hpp"
#include "config/case_file.hpp"
#include "geometry/open_channel.hpp"
#include "geometry/presets.hpp"
#include "sim/runner.hpp"

namespace gs {

struct CaseSetup {
  std::unique_ptr<SimState> state;
  std::unique_ptr<PressureScheme> scheme;
  OutputPlan output;
  StabilityLimits stability;
  std::vector<Observer> observers;
  double end_time = 0.0;
  double reference_speed = 0.0;
  RunCost cost;  // at the start: particles, first time step, steps to the end time
  std::string description;
  std::vector<std::string> warnings;  // shown by `check` and logged by `run`
};

// Throws config::CaseError, placed at the parameters concerned, when the case is valid key by key
// but inconsistent as a whole (a length that is not a whole number of spacings, too few wall
// layers for the kernel support, a tank lower than its water, more particles than fit in memory).
CaseSetup set_up(const config::CaseFile& c);

FluidProperties fluid_properties(const config::CaseFile& c);

// The case's discharge per unit width q = flow.discharge / flow.flume_width (m^2/s).
double case_unit_discharge(const config::CaseFile& c);

// The open channel's levels, discharge and proportions from [bed], [flow], [inflow], [geometry] and
// [analysis] (geometry.type = "open_channel").
OpenChannelSpec open_channel_spec(const config::CaseFile& c, const BedClosures& bed);

// The tanks of geometry.type = "dam_break" and "still_water" from [geometry].
DamBreakSpec dam_break_spec(const config::CaseFile& c);
StillWaterSpec still_water_spec(const config::CaseFile& c);

}  // namespace gs
