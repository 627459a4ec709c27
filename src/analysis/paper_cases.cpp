#include "analysis/paper_cases.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "case/setup.hpp"

namespace gs {

namespace {

// Table 1: bed B1 (z_t = 36.6 mm, z_c = 87.6 mm) and B2 (z_t = -5.5 mm, z_c = 71.5 mm), the measuring
// discharge Q and the water surface z_ws.
const std::array<PaperCase, 8>& table_1() {
  static const std::array<PaperCase, 8> t{{
      {"B1-Q90", 0.0366, 0.0876, 0.090, 0.217},
      {"B1-Q120", 0.0366, 0.0876, 0.120, 0.248},
      {"B1-Q150", 0.0366, 0.0876, 0.150, 0.271},
      {"B1-Q180", 0.0366, 0.0876, 0.180, 0.296},
      {"B2-Q90", -0.0055, 0.0715, 0.090, 0.200},
      {"B2-Q150", -0.0055, 0.0715, 0.150, 0.256},
      {"B2-Q220", -0.0055, 0.0715, 0.220, 0.306},
      {"B2-Q250", -0.0055, 0.0715, 0.250, 0.330},
  }};
  return t;
}

bool near_level(double a, double b) { return std::abs(a - b) <= paper_level_tolerance; }
bool near_relative(double a, double b) { return std::abs(a - b) <= paper_relative_tolerance * std::abs(b); }

}  // namespace

PhysicalInputs physical_inputs(const config::CaseFile& c) {
  PhysicalInputs in;
  in.z_t = c.real("bed.trough");
  in.z_c = c.real("bed.crest");
  in.bed_slope = c.real("fluid.bed_slope");
  in.unit_discharge = case_unit_discharge(c);
  in.z_ws = c.real("flow.water_surface");
  return in;
}

std::optional<PaperCase> matching_paper_case(const PhysicalInputs& in) {
  if (!near_relative(in.bed_slope, paper_bed_slope)) return std::nullopt;
  for (const PaperCase& p : table_1())
    if (near_level(in.z_t, p.z_t) && near_level(in.z_c, p.z_c) && near_level(in.z_ws, p.z_ws) &&
        near_relative(in.unit_discharge, p.discharge / paper_flume_width))
      return p;
  return std::nullopt;
}

std::string paper_match_tolerance() {
  return fmt::format(
      "z_t, z_c and z_ws within {:g} mm of Table 1's, q = Q/B_w within {:g} % of Q/{:.2f} m and S0 within {:g} % of "
      "{:g}",
      1e3 * paper_level_tolerance, 100 * paper_relative_tolerance, paper_flume_width, 100 * paper_relative_tolerance,
      paper_bed_slope);
}

}  // namespace gs
