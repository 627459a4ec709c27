#include "io/manifest.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "io/output_file.hpp"

namespace gs::io {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view header = "# Files gravelsph wrote in this run folder (a name ending in / is a folder).\n";

// The names each run folder's manifest lists, as this process knows them, by absolute folder path.
std::mutex manifests_mutex;
std::map<std::string, std::set<std::string>> manifests;

std::string key_of(const fs::path& dir) { return fs::absolute(dir.empty() ? fs::path(".") : dir).lexically_normal(); }

// A name of the folder itself: no '/' but a folder's trailing one, not "." or "..". Anything else in a
// manifest (an edited one) lists nothing, so that --overwrite never reaches outside the folder.
bool entry_of_the_folder(std::string_view name) {
  if (name.ends_with('/')) name.remove_suffix(1);
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string_view::npos;
}

std::set<std::string> read_entries(const fs::path& manifest) {
  std::ifstream in(manifest);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", manifest.string()));
  std::set<std::string> names;
  // A last line without its line break was cut short by a kill: it lists nothing.
  for (std::string line; std::getline(in, line);)
    if (!in.eof() && !line.empty() && line.front() != '#' && entry_of_the_folder(line)) names.insert(line);
  return names;
}

// Appends text to the manifest with one write, reporting a failure.
void append(const fs::path& manifest, std::string_view text) {
  const int fd = ::open(manifest.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) fail(manifest, "opening the run's manifest", errno);
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int error = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size())) fail(manifest, "listing a file in the run's manifest", n < 0 ? error : ENOSPC);
}

// Lists name in the manifest of dir, if dir has one.
void note(const fs::path& dir, const std::string& name) {
  const std::string key = key_of(dir);
  const fs::path manifest = fs::path(key) / manifest_name;
  const std::lock_guard<std::mutex> guard(manifests_mutex);
  auto it = manifests.find(key);
  if (it == manifests.end()) {
    if (!fs::exists(manifest)) return;
    it = manifests.emplace(key, read_entries(manifest)).first;
  }
  if (it->second.contains(name)) return;
  append(manifest, name + "\n");
  it->second.insert(name);
}

}  // namespace

void start_manifest(const fs::path& dir, const std::vector<std::string>& names) {
  std::set<std::string> listed{manifest_name};
  std::string text(header);
  text += std::string(manifest_name) + "\n";
  for (const auto& n : names)
    if (listed.insert(n).second) text += n + "\n";
  const fs::path manifest = dir / manifest_name;
  const int fd = ::open(manifest.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(manifest, "creating the run's manifest", errno);
  const ssize_t n = ::write(fd, text.data(), text.size());
  int error = 0;
  if (n != static_cast<ssize_t>(text.size()))
    error = n < 0 ? errno : ENOSPC;
  else if (::fsync(fd) != 0)
    error = errno;
  ::close(fd);
  if (error != 0) fail(manifest, "writing the run's manifest", error);
  const std::lock_guard<std::mutex> guard(manifests_mutex);
  manifests[key_of(dir)] = std::move(listed);
}

void note_written(const fs::path& file) { note(file.parent_path(), file.filename().string()); }

void note_written_folder(const fs::path& sub) {
  const fs::path s = sub.lexically_normal();
  const fs::path name = s.has_filename() ? s.filename() : s.parent_path().filename();
  const fs::path parent = s.has_filename() ? s.parent_path() : s.parent_path().parent_path();
  note(parent, name.string() + "/");
}

bool has_manifest(const fs::path& dir) { return fs::exists(dir / manifest_name); }

std::set<std::string> manifest_entries(const fs::path& dir) { return read_entries(dir / manifest_name); }

std::vector<std::string> unlisted_entries(const fs::path& dir) {
  const std::set<std::string> listed = manifest_entries(dir);
  std::vector<std::string> unlisted;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string name = entry.path().filename().string();
    if (entry.is_directory() && !entry.is_symlink()) name += "/";
    if (!listed.contains(name)) unlisted.push_back(name);
  }
  std::sort(unlisted.begin(), unlisted.end());
  return unlisted;
}

void remove_listed(const fs::path& dir, const std::set<std::string>& keep) {
  const std::set<std::string> listed = manifest_entries(dir);
  // The manifest itself stays: start_manifest() writes it anew.
  for (const auto& name : listed) {
    if (keep.contains(name) || name == manifest_name) continue;
    const fs::path p = dir / (name.ends_with('/') ? name.substr(0, name.size() - 1) : name);
    std::error_code error;
    fs::remove_all(p, error);
    if (error) throw std::runtime_error(fmt::format("{}: removing it failed: {}", p.string(), error.message()));
  }
  const std::lock_guard<std::mutex> guard(manifests_mutex);
  manifests.erase(key_of(dir));
}

}  // namespace gs::io
