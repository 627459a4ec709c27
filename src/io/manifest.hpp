#pragma once
// The manifest of a run folder, manifest.txt: every file gravelsph wrote in the folder, one name a
// line. A file is listed before it is created, so that a kill never leaves a file of the run
// unlisted; a name that ends in '/' is a folder written whole (analysis/, report/). `run --overwrite`
// removes what the manifest lists and refuses a folder that holds anything else.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace gs::io {

inline constexpr const char* manifest_name = "manifest.txt";

// Starts the manifest of a run folder that holds nothing of an earlier run: it lists itself and names.
void start_manifest(const std::filesystem::path& dir, const std::vector<std::string>& names);

// Lists file in its folder's manifest unless it is listed already; does nothing when the folder has
// no manifest (a file written outside a run folder). Throws std::runtime_error when the manifest
// cannot be written.
void note_written(const std::filesystem::path& file);
// Lists the folder sub as written whole ("sub/") in the manifest of the folder that holds it.
void note_written_folder(const std::filesystem::path& sub);

[[nodiscard]] bool has_manifest(const std::filesystem::path& dir);
// The names dir's manifest lists; throws std::runtime_error when it has none.
[[nodiscard]] std::set<std::string> manifest_entries(const std::filesystem::path& dir);
// The entries of dir that its manifest does not list, each a name (a folder's with a trailing '/').
[[nodiscard]] std::vector<std::string> unlisted_entries(const std::filesystem::path& dir);
// Removes every entry of dir that its manifest lists, except those named in keep.
void remove_listed(const std::filesystem::path& dir, const std::set<std::string>& keep);

}  // namespace gs::io
