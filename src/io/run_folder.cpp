#include "io/run_folder.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>

#include "io/manifest.hpp"

namespace gs::io {

namespace fs = std::filesystem;

namespace {

// Holds nothing, or nothing but the lock of a run that stopped before it wrote anything.
bool vacant(const fs::path& p) {
  if (!fs::exists(p)) return true;
  if (!fs::is_directory(p)) return false;
  return std::all_of(fs::directory_iterator(p), fs::directory_iterator(),
                     [](const fs::directory_entry& e) { return e.path().filename() == lock_name; });
}

// Throws unless everything dir holds is listed in its manifest.
void require_only_run_files(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw std::invalid_argument(fmt::format("--overwrite refused: {} is not a folder", dir.string()));
  if (!has_manifest(dir))
    throw std::invalid_argument(fmt::format(
        "--overwrite refused: {} holds no {}, so nothing in it is known to be a run's (a folder of your own, or "
        "a run of an older gravelsph): empty it yourself or choose another --out",
        dir.string(), manifest_name));
  const std::vector<std::string> foreign = unlisted_entries(dir);
  if (!foreign.empty())
    throw std::invalid_argument(fmt::format(
        "--overwrite refused: {} holds what its run did not write: {} (the run's files are listed in {}); move "
        "them out or choose another --out",
        dir.string(), fmt::join(foreign, ", "), (dir / manifest_name).string()));
}

// Whether another gravelsph holds the lock of dir, which holds a lock file already (none is created).
bool in_use(const fs::path& dir) {
  return fs::exists(dir / lock_name) && !FolderLock::try_lock(dir).has_value();
}

std::string taken_message(const fs::path& dir) {
  if (in_use(dir)) return in_use_message(dir);
  return fmt::format("run folder {} is not empty (an earlier run?); choose another --out or add --overwrite",
                     dir.string());
}

// dir made the run's, locked, or nullopt when it is taken (numbered: try the next name) or in use.
std::optional<RunFolder> take(const fs::path& dir, bool overwrite, bool numbered) {
  if (!vacant(dir)) {
    if (numbered && !overwrite) return std::nullopt;
    if (!overwrite) throw std::invalid_argument(taken_message(dir));
    if (in_use(dir)) throw std::invalid_argument(in_use_message(dir));
    require_only_run_files(dir);
  }
  fs::create_directories(dir);
  std::optional<FolderLock> lock = FolderLock::try_lock(dir);
  if (!lock) {
    if (numbered && !overwrite) return std::nullopt;
    throw std::invalid_argument(in_use_message(dir));
  }
  // Under the lock, again: another run may have written the folder since it was looked at.
  if (!vacant(dir)) {
    if (numbered && !overwrite) return std::nullopt;
    if (!overwrite) throw std::invalid_argument(taken_message(dir));
    require_only_run_files(dir);
    remove_listed(dir, {lock_name});
  }
  start_manifest(dir, {lock_name});
  return RunFolder{dir, std::move(*lock)};
}

}  // namespace

bool is_plain_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

RunFolder create_run_folder(const fs::path& requested, const std::string& case_name, bool overwrite) {
  if (!is_plain_name(case_name))
    throw std::invalid_argument(
        fmt::format("case.name '{}' names the run folder: use letters, digits, '_', '-' and '.' only", case_name));
  if (!requested.empty()) return *take(requested, overwrite, false);
  for (int k = 1;; ++k) {
    const fs::path dir = fs::path("runs") / (k == 1 ? case_name : fmt::format("{}-{}", case_name, k));
    if (auto folder = take(dir, overwrite, true)) return std::move(*folder);
  }
}

RunFolder lock_run_folder(const fs::path& dir) {
  std::optional<FolderLock> lock = FolderLock::try_lock(dir);
  if (!lock) throw std::invalid_argument(in_use_message(dir));
  return RunFolder{dir, std::move(*lock)};
}

}  // namespace gs::io
