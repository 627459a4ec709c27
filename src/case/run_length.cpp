#include "case/run_length.hpp"

#include <fmt/format.h>

namespace gs {

void warn_about_run_length(const config::CaseFile& c, std::vector<std::string>& warnings) {
  if (c.string("geometry.type") != "open_channel") return;
  const double end = c.real("numerics.end_time");
  const double from = c.real("analysis.window_start"), to = c.real("analysis.window_end");
  if (end < from)
    warnings.push_back(fmt::format(
        "numerics.end_time = {:g} s is before the analysis window (analysis.window_start = {:g} s): `analyse` will "
        "find no snapshot in it unless given --from and --to",
        end, from));
  else if (end < to)
    warnings.push_back(fmt::format(
        "numerics.end_time = {:g} s is before the end of the analysis window (analysis.window_end = {:g} s): the "
        "averages will cover {:g} to {:g} s only",
        end, to, from, end));
  if (c.string("outflow.control") == "auto" && end < c.real("outflow.spin_up"))
    warnings.push_back(fmt::format(
        "numerics.end_time = {:g} s is before the outlet's spin-up ends (outflow.spin_up = {:g} s): the wall height "
        "H_ow may still be moving at the end, and the flow is not steady until it stops",
        end, c.real("outflow.spin_up")));
}

}  // namespace gs
