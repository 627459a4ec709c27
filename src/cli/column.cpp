// `gravelsph column CASE`: the 1D column model of a uniform channel or of an open channel's measuring
// section, as a CSV profile; with --fit KEY, the value of one closure parameter that carries the discharge.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "case/bed_setup.hpp"
#include "case/case_schema.hpp"
#include "case/column_fit.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "column/column_model.hpp"
#include "config/case_file.hpp"
#include "io/counted.hpp"
#include "io/csv_writer.hpp"

namespace gs::cli {

int column(const CaseArgs& a, double discharge, const std::string& out, int cells) {
  namespace fs = std::filesystem;
  const auto c = config::CaseFile::load(a.file, case_schema(), a.overrides);
  if (const std::string type = c.string("geometry.type"); type != "uniform_channel" && type != "open_channel")
    throw config::CaseError(
        {c.locate("geometry.type",
                  "the column model needs a bed under uniform flow: geometry.type = 'uniform_channel' or "
                  "'open_channel'")});
  const auto bed = bed_closures(c);
  auto in = column_input(c, bed);
  in.cells = cells;
  const auto p = discharge > 0 ? solve_column_for_discharge(in, discharge) : solve_column(in);
  const fs::path file = out.empty() ? fs::path(c.string("case.name") + "_column.csv") : fs::path(out);
  io::CsvWriter csv(file, {"z [m]", "u [m/s]", "dudz [1/s]", "porosity [-]", "mixing_length [m]", "stress [Pa]"},
                    fmt::format("column model of {}: z_ws = {:.6g} m, q = {:.6g} m^2/s", a.file, p.z_ws, p.discharge));
  for (std::size_t i = 0; i < p.z.size(); ++i)
    csv.row({p.z[i], p.u[i], p.dudz[i], p.phi[i], p.mixing_length[i], p.stress[i]});
  const double u_star = std::sqrt(in.force * (p.z_ws - bed.z_c()));
  // An open channel's q against its flume's Q; a uniform channel has no flume width.
  const std::string flume = c.applies("flow.discharge")
                                ? fmt::format(" (Q = {:.2f} l/s over {:g} m; the case's Q = {:.2f} l/s)",
                                              1000 * c.real("flow.flume_width") * p.discharge,
                                              c.real("flow.flume_width"), 1000 * c.real("flow.discharge"))
                                : std::string();
  fmt::print(stderr,
             "column model: z_b = {:.4f} m, z_ws = {:.4f} m, q = {:.5f} m^2/s{}, surface velocity {:.4f} m/s, "
             "u* = {:.4f} m/s, {}, {}\n",
             bed.z_b, p.z_ws, p.discharge, flume, p.u.back(), u_star, io::counted(p.z.size(), "cell"),
             io::counted(p.iterations, "iteration"));
  std::cout << file.string() << std::endl;
  return exit_success;
}

int column_fit(const CaseArgs& a, const std::string& key, double discharge) {
  const ColumnFitResult fit = fit_column_parameter(a.file, a.overrides, key, discharge);
  fmt::print(stderr, "column model: {} = {:.6g} carries q = {:.6g} m^2/s (target {:.6g}, {}) at the case's z_ws\n", key,
             fit.value, fit.discharge, fit.target, io::counted(static_cast<std::uint64_t>(fit.solves), "column solve"));
  fmt::print("{} = {:.6g}\n", key, fit.value);
  return exit_success;
}

}  // namespace gs::cli
