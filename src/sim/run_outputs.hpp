#pragma once
// The files a run writes as it goes: HDF5 snapshots with their XDMF index, diagnostics.csv,
// probes.csv and the observers' series. A resumed run continues them: every series keeps the rows it
// had at the checkpoint and appends, and the snapshots keep their numbering.
#include <cstdint>
#include <optional>
#include <vector>

#include "io/csv_writer.hpp"
#include "io/snapshot_writer.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/runner.hpp"
#include "sim/step_driver.hpp"

namespace gs {

// How far an earlier run's files went at its checkpoint.
struct OutputCounts {
  std::uint64_t rows = 0;       // of every series (one per record())
  std::uint64_t snapshots = 0;  // files written
};

class RunOutputs {
 public:
  // Opens the files in plan.dir, none when it is empty (the observers are measured all the same).
  // With `resumed` the files are an earlier run's, continued after the counts it gives.
  RunOutputs(const OutputPlan& plan, const std::vector<Observer>& observers, std::optional<OutputCounts> resumed);
  // One row of every series at the state's time, dt being the step that led there.
  void record(SimState& state, double dt);
  void snapshot(const SimState& state, StepDriver& driver);
  [[nodiscard]] const OutputCounts& counts() const { return counts_; }

 private:
  const OutputPlan& plan_;
  const std::vector<Observer>& observers_;
  OutputCounts counts_;
  std::optional<io::SnapshotWriter> snapshots_;
  std::optional<io::CsvWriter> diagnostics_, probes_;
  std::vector<io::CsvWriter> observed_;
  std::vector<std::int32_t> kind_;  // reused buffer for the kind field
};

}  // namespace gs
