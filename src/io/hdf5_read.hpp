// HDF5 helpers shared by the snapshot and checkpoint writers (RAII identifiers, error checks, files
// built in memory) and a small reader for tests and post-processing tools.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gs::io {

namespace h5 {

// Owns one HDF5 identifier and releases it with the matching H5?close.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);

  Id(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
  Id(Id&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Id& operator=(Id&&) = delete;
  ~Id() { close(); }

  hid_t get() const noexcept { return id_; }
  // Releases the identifier now; returns the HDF5 status (negative on failure).
  herr_t close() noexcept;

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Disables HDF5's automatic error-stack printing: failures surface as exceptions.
void silence_errors();

// Throws std::runtime_error "<file>: <what> failed (HDF5: <innermost cause>)".
[[noreturn]] void fail(const std::filesystem::path& file, std::string_view what);

// Returns status unchanged when it is non-negative, otherwise calls fail().
herr_t check(herr_t status, const std::filesystem::path& file, std::string_view what);

// Wraps a freshly created identifier, calling fail() if it is invalid.
Id own(hid_t id, Id::Closer closer, const std::filesystem::path& file, std::string_view what);

// A new HDF5 file held in memory only (the core driver without a backing store), named file in
// messages. Written out with image() and io::replace_file(), so that HDF5 itself never writes to the
// disk: a full disk is one failed write with its reason, and no file is left open in the library.
Id create_in_memory(const std::filesystem::path& file);
// The bytes of an open file, as they would be on disk.
std::vector<std::byte> image(hid_t file_id, const std::filesystem::path& file);

}  // namespace h5

struct H5Data {
  std::vector<double> values;  // row-major
  std::vector<hsize_t> dims;   // empty for a scalar dataspace
  std::string unit;            // the "unit" attribute, empty if absent
};

// Reads a numeric dataset, converting integers to double.
H5Data read_dataset(const std::filesystem::path& file, const std::string& name);
// Reads a scalar fixed- or variable-length string dataset.
std::string read_string_dataset(const std::filesystem::path& file, const std::string& name);
// Reads a numeric attribute of the root group, converted to double.
double read_root_attribute_double(const std::filesystem::path& file, const std::string& name);
// Reads a string attribute of the root group.
std::string read_root_attribute_string(const std::filesystem::path& file, const std::string& name);

}  // namespace gs::io
