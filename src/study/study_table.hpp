#pragma once
// The comparison table of a study: one row per variant from the files its run folder holds
// (summary.toml, resolved.toml, analysis/summary.toml, diagnostics.csv, open_channel.csv), written
// as study_dir/table.csv for scripts/study_report.py. A figure a variant does not have is NaN.
#include <filesystem>
#include <string>
#include <vector>

namespace gs::study {

struct TableRow {
  std::string variant, status, case_name, geometry, scheme;
  std::vector<double> values;  // one per table_columns()
};

// The numeric columns, each with its unit: steps, wall time, mass drift, the open channel's steadiness
// (the time from which it is steady), uniformity, depth, discharge error and wall height, the noise
// figures, RMSE, the log-law and sigmoid fits (Tables 4-5), the standing wave's period, energy decay
// and level drift.
const std::vector<std::string>& table_columns();

// The row of a run folder; status is the study's word for it ("finished", "failed", ...).
TableRow table_row(const std::string& variant, const std::string& status, const std::filesystem::path& run_folder);

// CSV with the header variant,status,case,geometry,scheme then table_columns(); text cells have no commas.
void write_table(const std::filesystem::path& file, const std::vector<TableRow>& rows);

}  // namespace gs::study
