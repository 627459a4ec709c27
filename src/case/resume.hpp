#pragma once
// What a resumed run continues from: the case of its run folder (resolved.toml) and the newest
// checkpoint of that folder that is whole, was written for that case and holds a state the case allows.
#include <filesystem>
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace gs {

// The keys a resume may change, with --set or in resolved.toml: the end time and the checkpoint
// interval, which leave the steps already taken as they were.
const std::vector<std::string>& resumable_keys();

// The case of the run in dir: its resolved.toml, which holds every parameter (its case.toml may include
// a file that cannot be found from the folder), with overrides of resumable keys only; another key is
// refused with std::invalid_argument.
config::CaseFile resumed_case(const std::filesystem::path& dir, const std::vector<std::string>& overrides);

// The keys, other than the resumable ones, whose values differ between two resolved cases, each as
// "KEY = VALUE in the checkpoint, VALUE in resolved.toml" (recorded: the text of the checkpoint's case).
std::vector<std::string> case_differences(const std::string& recorded, const config::CaseFile& c);

// Throws std::runtime_error naming the file, the entry and the particle when the checkpoint's particles
// are not a state the case allows: every value finite, density and mass positive, porosity in (0, 1],
// kinds known, every particle array of one length, time finite and not negative.
void check_checkpoint_state(const std::filesystem::path& checkpoint);

struct ResumePoint {
  std::filesystem::path checkpoint;
  std::vector<std::string> passed_over;  // each checkpoint not taken, and why
};

// The newest checkpoint of dir (checkpoint.h5, then the one before it) that verify_checkpoint() and
// check_checkpoint_state() accept. Throws std::invalid_argument when it was written for another case
// than c (naming the keys that differ), or when no checkpoint can be resumed from (saying why for each).
ResumePoint choose_checkpoint(const std::filesystem::path& dir, const config::CaseFile& c);

}  // namespace gs
