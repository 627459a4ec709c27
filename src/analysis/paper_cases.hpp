#pragma once
// The paper's eight tests (Kazemi et al. 2020, Table 1, in the flume of Section 2: slope S0 = 0.0027,
// width 0.90 m) and whether a run's physical inputs are one of them. Only a run that is one of these
// tests may be read against the paper's figures (Tables 3-5) and the experiment's depth.
#include <optional>
#include <string>

#include "config/case_file.hpp"

namespace gs {

// The inputs that make a run one experiment: the bed's levels, the slope, the discharge per unit width
// q = Q / B_w and the water surface.
struct PhysicalInputs {
  double z_t = 0.0, z_c = 0.0, bed_slope = 0.0, unit_discharge = 0.0, z_ws = 0.0;  // m, -, m^2/s, m
};

struct PaperCase {
  std::string test;                                          // Table 1's test id, "B1-Q90"
  double z_t = 0.0, z_c = 0.0, discharge = 0.0, z_ws = 0.0;  // m, m, Q in m^3/s, m
};

// How near a run's inputs must be to a test's: levels (z_t, z_c, z_ws) within half a millimetre (Table 1
// gives z_ws to the millimetre), q and S0 within half a percent.
inline constexpr double paper_level_tolerance = 0.0005;    // m
inline constexpr double paper_relative_tolerance = 0.005;  // of q and of S0
inline constexpr double paper_bed_slope = 0.0027;
inline constexpr double paper_flume_width = 0.90;  // m

// The physical inputs of a case (an open channel's [bed], [fluid] and [flow]).
PhysicalInputs physical_inputs(const config::CaseFile& c);

// The Table 1 test whose inputs these are within the tolerances; none when they match no test.
std::optional<PaperCase> matching_paper_case(const PhysicalInputs& in);

// The tolerances in words, for the summary and the report.
std::string paper_match_tolerance();

}  // namespace gs
