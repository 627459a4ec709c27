#pragma once
// Whether an open channel's end time leaves room for what its analysis and its outlet need: the
// averaging window (analysis.window_start to window_end) and, under the automatic wall-height control,
// the spin-up during which H_ow may still move (outflow.spin_up).
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace gs {

// Appends a warning for each: the end time before the window starts, before it ends, before the
// spin-up ends. Nothing for a case without the open channel.
void warn_about_run_length(const config::CaseFile& c, std::vector<std::string>& warnings);

}  // namespace gs
