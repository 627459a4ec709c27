// `gravelsph column CASE`: the 1D column model of a uniform channel, as a CSV profile.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "case/bed_setup.hpp"
#include "case/case_schema.hpp"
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
  if (c.string("geometry.type") != "uniform_channel")
    throw config::CaseError({c.locate("geometry.type", "the column model needs geometry.type = 'uniform_channel'")});
  const auto bed = bed_closures(c);
  auto in = column_input(c, bed);
  in.cells = cells;
  const auto p = discharge > 0 ? solve_column_for_discharge(in, discharge) : solve_column(in);
  const fs::path file = out.empty() ? fs::path(c.string("case.name") + "_column.csv") : fs::path(out);
  io::CsvWriter csv(
      file, {"z [m]", "u [m/s]", "dudz [1/s]", "porosity [-]", "mixing_length [m]", "stress [Pa]"},
      fmt::format("column model of {}: z_ws = {:.6g} m, q = {:.6g} m^2/s", a.file, p.z_ws, p.discharge));
  for (std::size_t i = 0; i < p.z.size(); ++i)
    csv.row({p.z[i], p.u[i], p.dudz[i], p.phi[i], p.mixing_length[i], p.stress[i]});
  const double u_star = std::sqrt(in.force * (p.z_ws - bed.z_c()));
  fmt::print(stderr,
             "column model: z_b = {:.4f} m, z_ws = {:.4f} m, q = {:.5f} m^2/s (Q = {:.2f} l/s over 0.9 m), "
             "surface velocity {:.4f} m/s, u* = {:.4f} m/s, {}, {}\n",
             bed.z_b, p.z_ws, p.discharge, 1000 * 0.9 * p.discharge, p.u.back(), u_star, io::counted(p.z.size(), "cell"),
             io::counted(p.iterations, "iteration"));
  std::cout << file.string() << std::endl;
  return exit_success;
}

}  // namespace gs::cli
