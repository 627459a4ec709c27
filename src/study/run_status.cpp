#include "study/run_status.hpp"

#include <toml++/toml.h>

#include "io/checkpoint.hpp"

namespace gs::study {

namespace fs = std::filesystem;

RunStatus run_status(const fs::path& dir) {
  if (!fs::is_directory(dir) || fs::is_empty(dir)) return RunStatus::Absent;
  // The one before counts too: a resume falls back to it when the newest is damaged.
  const bool checkpoint =
      fs::exists(dir / "checkpoint.h5") || fs::exists(io::previous_checkpoint(dir / "checkpoint.h5"));
  if (fs::exists(dir / "summary.toml")) {
    try {
      const toml::table summary = toml::parse_file((dir / "summary.toml").string());
      if (summary["failed"].value_or(false)) return RunStatus::Failed;
      if (!summary["interrupted"].value_or(false)) return RunStatus::Finished;
    } catch (const toml::parse_error&) {
      // a summary cut short: as if there were none
    }
  }
  return checkpoint ? RunStatus::Resumable : RunStatus::Restart;
}

std::string to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Absent:
      return "new";
    case RunStatus::Finished:
      return "finished";
    case RunStatus::Failed:
      return "failed";
    case RunStatus::Resumable:
      return "resumable";
    case RunStatus::Restart:
      return "restart";
  }
  return "?";
}

}  // namespace gs::study
