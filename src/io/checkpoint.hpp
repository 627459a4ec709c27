#pragma once
// Checkpoint files: named numbers and arrays in one HDF5 file, from which a run continues bit-for-bit
// (what goes in is decided by the parts of the simulation, sim/state_checkpoint.hpp). A name may hold
// '/', which becomes an HDF5 group (e.g. "state/particles/x"), and a section is a writer or reader
// of the names under one prefix, so that each part names its own data without knowing where it sits.
//
// Every entry carries a CRC-32 of its values (attribute "crc32"), checked whenever it is read, and
// the root counts the entries ("entries"), so that a damaged, truncated or cut-down file is refused
// instead of resumed from.
//
// write_checkpoint() builds the file in memory, writes it to a temporary file in the target's folder,
// flushes it to the disk, reads it back and checks every entry, and only then puts it in place of the
// target, keeping the checkpoint it replaces as previous_checkpoint(target): a crash, a full disk or a
// failure while writing leaves the checkpoints as they were, and a resume whose newest checkpoint
// turns out damaged has the one before to fall back to.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gs::io {

struct CheckpointFile;  // the open HDF5 file, shared by a writer or reader and its sections

class CheckpointWriter {
 public:
  // A writer of the names under "<this prefix><name>/".
  [[nodiscard]] CheckpointWriter section(std::string_view name) const;
  void real(std::string_view name, double value);
  void count(std::string_view name, std::uint64_t value);
  void reals(std::string_view name, std::span<const double> values);
  void bytes(std::string_view name, std::span<const std::uint8_t> values);
  void ids(std::string_view name, std::span<const std::uint32_t> values);

 private:
  friend void write_checkpoint(const std::filesystem::path&, const std::function<void(CheckpointWriter&)>&);
  CheckpointWriter(std::shared_ptr<CheckpointFile> file, std::string prefix);
  std::shared_ptr<CheckpointFile> file_;
  std::string prefix_;
};

// Writes file through `fill`, as described above. Throws std::runtime_error naming the file and the
// reason when HDF5 or the file system fails, and passes on what fill throws; either way no temporary
// file is left and the checkpoints in place are untouched.
void write_checkpoint(const std::filesystem::path& file, const std::function<void(CheckpointWriter&)>& fill);

// Where write_checkpoint(file) keeps the checkpoint it replaced: "checkpoint.h5" keeps
// "checkpoint.previous.h5".
[[nodiscard]] std::filesystem::path previous_checkpoint(const std::filesystem::path& file);

// Every checkpoint this process writes from now on carries text as its root entry "case" (the
// resolved case of the run), which a resume compares with the case it is given.
void record_case_in_checkpoints(std::string text);

// Reads every entry of a checkpoint and checks it against its checksum and the root's count of
// entries; throws std::runtime_error naming the file and what is wrong (the entry, or why HDF5
// cannot open the file).
void verify_checkpoint(const std::filesystem::path& file);

class CheckpointReader {
 public:
  // Opens a checkpoint that write_checkpoint() wrote; throws std::runtime_error if it cannot, or if
  // it was written in another format.
  explicit CheckpointReader(const std::filesystem::path& file);
  [[nodiscard]] CheckpointReader section(std::string_view name) const;
  // Each throws std::runtime_error naming the file and the entry when it is missing, of another
  // shape or does not match its checksum.
  [[nodiscard]] double real(std::string_view name) const;
  [[nodiscard]] std::uint64_t count(std::string_view name) const;
  [[nodiscard]] std::vector<double> reals(std::string_view name) const;
  [[nodiscard]] std::vector<std::uint8_t> bytes(std::string_view name) const;
  [[nodiscard]] std::vector<std::uint32_t> ids(std::string_view name) const;
  // The bytes of an entry as text (the root's "case").
  [[nodiscard]] std::string text(std::string_view name) const;
  [[nodiscard]] bool has(std::string_view name) const;
  [[nodiscard]] const std::filesystem::path& path() const;

 private:
  CheckpointReader(std::shared_ptr<CheckpointFile> file, std::string prefix);
  std::shared_ptr<CheckpointFile> file_;
  std::string prefix_;
};

}  // namespace gs::io
