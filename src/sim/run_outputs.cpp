#include "sim/run_outputs.hpp"

#include <fmt/format.h>

#include <string>

#include "observers/diagnostics.hpp"

namespace gs {

namespace {

const std::vector<std::string> diagnostics_columns{"time [s]",
                                                   "dt [s]",
                                                   "step",
                                                   "kinetic_energy [J/m]",
                                                   "potential_energy [J/m]",
                                                   "total_energy [J/m]",
                                                   "fluid_mass [kg/m]",
                                                   "fluid_particles",
                                                   "max_density_variation [-]",
                                                   "mean_neighbours"};

}  // namespace

RunOutputs::RunOutputs(const OutputPlan& plan, const std::vector<Observer>& observers,
                       std::optional<OutputCounts> resumed)
    : plan_(plan), observers_(observers), counts_(resumed.value_or(OutputCounts{})) {
  if (plan.dir.empty()) return;
  // A series opened afresh, or continued after the rows it had at the checkpoint.
  auto open = [&](const std::string& file, const std::vector<std::string>& columns, const std::string& comment = "") {
    return resumed ? io::CsvWriter::continued(plan.dir / file, columns, resumed->rows)
                   : io::CsvWriter(plan.dir / file, columns, comment);
  };
  snapshots_.emplace(plan.dir, plan.case_text);
  snapshots_->set_kind_legend(kind_legend);
  if (resumed) snapshots_->resume(resumed->snapshots);
  diagnostics_ = open("diagnostics.csv", diagnostics_columns);
  if (!plan.probes.empty()) {
    std::vector<std::string> cols{"time [s]"};
    for (const auto& p : plan.probes) cols.push_back(fmt::format("p(x={:g} z={:g}) [Pa]", p[0], p[1]));
    probes_ = open("probes.csv", cols, "pressure at the probe points, kernel average of fluid particles");
  }
  for (const auto& o : observers) {
    std::vector<std::string> cols{"time [s]"};
    cols.insert(cols.end(), o.columns.begin(), o.columns.end());
    observed_.push_back(open(o.file, cols));
  }
}

void RunOutputs::record(SimState& state, double dt) {
  ++counts_.rows;
  if (!state.neighbours.built()) state.neighbours.build(state.particles, state.domain);
  const Diagnostics d = measure(state);
  if (diagnostics_)
    diagnostics_->row({state.time, dt, static_cast<double>(state.step), d.kinetic, d.potential, d.kinetic + d.potential,
                       d.fluid_mass, static_cast<double>(d.fluid_count), d.max_density_variation, d.mean_neighbours});
  if (probes_) {
    std::vector<double> row{state.time};
    for (const auto& p : plan_.probes) row.push_back(probe_pressure(state, p[0], p[1]));
    probes_->row(row);
  }
  for (std::size_t k = 0; k < observers_.size(); ++k) {
    std::vector<double> row{state.time};
    const auto v = observers_[k].measure(state);
    row.insert(row.end(), v.begin(), v.end());
    if (k < observed_.size()) observed_[k].row(row);
  }
}

void RunOutputs::snapshot(const SimState& state, StepDriver& driver) {
  ++counts_.snapshots;
  if (!snapshots_) return;
  const auto& ps = state.particles;
  kind_.assign(ps.kind.size(), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) kind_[i] = static_cast<std::int32_t>(ps.kind[i]);
  io::Snapshot snap;
  snap.time = state.time;
  snap.step = state.step;
  snap.x = ps.x;
  snap.z = ps.z;
  snap.scalars = {
      {"density", "kg/m^3", ps.rho}, {"pressure", "Pa", ps.p}, {"mass", "kg/m", ps.m}, {"porosity", "-", ps.phi}};
  driver.snapshot_fields(state, snap.scalars);
  snap.vectors = {{"velocity", "m/s", ps.u, ps.w}};
  snap.ints = {{"kind", kind_}};
  snap.id = ps.id;
  snapshots_->write(snap);
}

}  // namespace gs
