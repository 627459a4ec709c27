#pragma once
// Where a run writes. A run never writes into an earlier run's folder unless asked to, never removes
// what it did not write, and never writes a folder that another gravelsph is writing.
#include <filesystem>
#include <string>
#include <string_view>

#include "io/folder_lock.hpp"

namespace gs::io {

// A run folder, locked for as long as this object lives.
struct RunFolder {
  std::filesystem::path dir;
  FolderLock lock;
};

// Whether name can name a run folder: letters, digits, '_', '-' and '.' only, and not "." or "..".
[[nodiscard]] bool is_plain_name(std::string_view name);

// requested empty: runs/<case name>, or runs/<case name>-2, -3, ... if taken.
// requested given: that folder, refused when it holds anything unless overwrite. --overwrite removes
// what the folder's manifest lists and refuses a folder that holds anything else (or no manifest).
// Either is refused when another gravelsph is writing the folder. The folder returned is locked and
// holds a new manifest. Refusals are std::invalid_argument; case_name must be a plain name.
RunFolder create_run_folder(const std::filesystem::path& requested, const std::string& case_name, bool overwrite);

// An earlier run's folder, locked for a resume; std::invalid_argument when another gravelsph is writing it.
RunFolder lock_run_folder(const std::filesystem::path& dir);

}  // namespace gs::io
