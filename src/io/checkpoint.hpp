#pragma once
// Checkpoint files: named numbers and arrays in one HDF5 file, from which a run continues bit-for-bit
// (what goes in is decided by the parts of the simulation, sim/state_checkpoint.hpp). A name may hold
// '/', which becomes an HDF5 group (e.g. "state/particles/x"), and a section is a writer or reader
// of the names under one prefix, so that each part names its own data without knowing where it sits.
//
// write_checkpoint() writes to a temporary file in the target's folder, flushes it to disk and only
// then renames it over the target: a crash or a failure while writing leaves the previous checkpoint
// as it was.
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

// Writes file through `fill`, atomically as described above. Throws std::runtime_error naming the
// file when HDF5 or the file system fails, and passes on what fill throws; either way no temporary
// file is left and the previous file is untouched.
void write_checkpoint(const std::filesystem::path& file, const std::function<void(CheckpointWriter&)>& fill);

class CheckpointReader {
 public:
  // Opens a checkpoint that write_checkpoint() wrote; throws std::runtime_error if it cannot, or if
  // it was written in another format.
  explicit CheckpointReader(const std::filesystem::path& file);
  [[nodiscard]] CheckpointReader section(std::string_view name) const;
  // Each throws std::runtime_error naming the file and the entry when it is missing or of another shape.
  [[nodiscard]] double real(std::string_view name) const;
  [[nodiscard]] std::uint64_t count(std::string_view name) const;
  [[nodiscard]] std::vector<double> reals(std::string_view name) const;
  [[nodiscard]] std::vector<std::uint8_t> bytes(std::string_view name) const;
  [[nodiscard]] std::vector<std::uint32_t> ids(std::string_view name) const;
  [[nodiscard]] const std::filesystem::path& path() const;

 private:
  CheckpointReader(std::shared_ptr<CheckpointFile> file, std::string prefix);
  std::shared_ptr<CheckpointFile> file_;
  std::string prefix_;
};

}  // namespace gs::io
