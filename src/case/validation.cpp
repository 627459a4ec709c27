#include "case/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "io/run_folder.hpp"

namespace gs {

namespace {

// The parameter that sets the domain's period.
const char* period_key(const config::CaseFile& c) {
  return c.applies("geometry.box_length") ? "geometry.box_length" : "geometry.channel_length";
}

struct Box {
  double x_lo, x_hi, z_lo, z_hi;
};

// The extent of the particles, or of the period along a periodic direction.
Box domain_box(const SimState& s) {
  const auto [x_lo, x_hi] = std::minmax_element(s.particles.x.begin(), s.particles.x.end());
  const auto [z_lo, z_hi] = std::minmax_element(s.particles.z.begin(), s.particles.z.end());
  Box b{*x_lo, *x_hi, *z_lo, *z_hi};
  if (s.domain.periodic_x) b.x_lo = s.domain.x_min, b.x_hi = s.domain.x_max;
  if (s.domain.periodic_z) b.z_lo = s.domain.z_min, b.z_hi = s.domain.z_max;
  return b;
}

}  // namespace

void validate_set_up(const config::CaseFile& c, const CaseSetup& s) {
  std::vector<config::Diagnostic> errors;
  const std::string& name = c.string("case.name");
  if (!io::is_plain_name(name))
    errors.push_back(c.locate("case.name", fmt::format("{:?} cannot name the run folder (runs/<case.name>): use "
                                                       "letters, digits, '_', '-' and '.' only",
                                                       name)));
  try {
    s.state->neighbours.check_periodic_domain(s.state->domain);
  } catch (const std::invalid_argument& e) {
    errors.push_back(c.locate(period_key(c), e.what()));
  }
  if (!s.output.probes.empty() && s.state->particles.size() > 0) {
    const Box b = domain_box(*s.state);
    const auto& probes = s.output.probes;
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const double x = probes[k][0], z = probes[k][1];
      if (x >= b.x_lo && x <= b.x_hi && z >= b.z_lo && z <= b.z_hi) continue;
      errors.push_back(c.locate(
          "output.probes", fmt::format("point {} (x, z) = ({:g}, {:g}) m lies outside the domain, x in [{:.6g}, {:.6g}] m "
                                       "and z in [{:.6g}, {:.6g}] m: it would record no pressure",
                                       k + 1, x, z, b.x_lo, b.x_hi, b.z_lo, b.z_hi)));
    }
  }
  if (!errors.empty()) throw config::CaseError(std::move(errors));
}

}  // namespace gs
