#pragma once
// Files written with every failure reported: the file, what was being done and the system's reason
// (its errno text, e.g. "No space left on device"). A write that fails leaves the file as it was before
// that write (a row cut short by a full disk is cut off again), and a file replaced as a whole is
// replaced atomically, so that a full disk or a kill damages nothing already written.
//
// Every file opened here is listed in its folder's manifest first, when the folder has one (a run
// folder, io/manifest.hpp).
#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string_view>

namespace gs::io {

// A file that could not be written (or flushed, renamed, listed): its message names the file and the
// system's reason.
class WriteFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  enum class Mode { Truncate, Append };
  // Messages name `shown` when given (the file that a temporary one will replace), else file.
  OutputFile(std::filesystem::path file, Mode mode, std::filesystem::path shown = {});
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  // Closes the file without reporting a failure: call close() to learn of one.
  ~OutputFile();

  // Appends bytes, all of them or none: on a failure the file is cut back to its length before the call.
  void write(std::span<const std::byte> bytes);
  void write(std::string_view text) { write(std::as_bytes(std::span(text.data(), text.size()))); }
  // Flushes what was written to the disk.
  void sync();
  void close();
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_, shown_;
  int fd_ = -1;
};

// Replaces file with contents: writes file.tmp, flushes it to the disk and renames it over file. On a
// failure file is as it was and no temporary is left.
void replace_file(const std::filesystem::path& file, std::span<const std::byte> contents);
inline void replace_file(const std::filesystem::path& file, std::string_view text) {
  replace_file(file, std::as_bytes(std::span(text.data(), text.size())));
}

// Renames from over to (both in one folder, which is then flushed to the disk), reporting a failure.
void rename_file(const std::filesystem::path& from, const std::filesystem::path& to);

// Flushes a folder's entries (the renames in it) to the disk.
void sync_folder(const std::filesystem::path& dir);

// Throws WriteFailed "FILE: WHAT failed: REASON" with the text of errno value `error`.
[[noreturn]] void fail(const std::filesystem::path& file, std::string_view what, int error);

}  // namespace gs::io
