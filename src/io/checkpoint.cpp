#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <stdexcept>
#include <system_error>

#include "io/hdf5_read.hpp"

namespace gs::io {

namespace {

// Bumped whenever the content changes, so that a run never resumes from a checkpoint it misreads.
constexpr std::uint64_t format_version = 2;

std::string full_name(const std::string& prefix, std::string_view name) { return prefix + std::string(name); }

// Flushes a file's (or folder's) data to the disk, so that a rename that follows cannot outlive it.
void sync_to_disk(const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::error_code error(errno, std::generic_category());
    if (fd >= 0) ::close(fd);
    throw std::runtime_error(fmt::format("{}: flushing to disk failed: {}", p.string(), error.message()));
  }
  ::close(fd);
}

}  // namespace

struct CheckpointFile {
  CheckpointFile(std::filesystem::path p, h5::Id file, h5::Id links)
      : path(std::move(p)), id(std::move(file)), link_properties(std::move(links)) {}
  std::filesystem::path path;
  h5::Id id;
  h5::Id link_properties;  // creates the groups of a name's '/' as needed (writing only)
};

// ---------------------------------------------------------------- writing

CheckpointWriter::CheckpointWriter(std::shared_ptr<CheckpointFile> file, std::string prefix)
    : file_(std::move(file)), prefix_(std::move(prefix)) {}

CheckpointWriter CheckpointWriter::section(std::string_view name) const {
  return {file_, full_name(prefix_, name) + "/"};
}

namespace {

// One dataset of n values (a scalar dataspace when scalar), of the given file and memory types.
void write_dataset(const CheckpointFile& f, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
                   std::size_t n, bool scalar) {
  const std::string what = fmt::format("writing checkpoint entry '{}'", name);
  const hsize_t dims[1] = {n};
  const h5::Id space =
      h5::own(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr), H5Sclose, f.path, what);
  const h5::Id dataset = h5::own(
      H5Dcreate2(f.id.get(), name.c_str(), file_type, space.get(), f.link_properties.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, f.path, what);
  if (n > 0) h5::check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), f.path, what);
}

}  // namespace

void CheckpointWriter::real(std::string_view name, double value) {
  write_dataset(*file_, full_name(prefix_, name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 1, true);
}

void CheckpointWriter::count(std::string_view name, std::uint64_t value) {
  write_dataset(*file_, full_name(prefix_, name), H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, 1, true);
}

void CheckpointWriter::reals(std::string_view name, std::span<const double> values) {
  write_dataset(*file_, full_name(prefix_, name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(),
                false);
}

void CheckpointWriter::bytes(std::string_view name, std::span<const std::uint8_t> values) {
  write_dataset(*file_, full_name(prefix_, name), H5T_STD_U8LE, H5T_NATIVE_UINT8, values.data(), values.size(), false);
}

void CheckpointWriter::ids(std::string_view name, std::span<const std::uint32_t> values) {
  write_dataset(*file_, full_name(prefix_, name), H5T_STD_U32LE, H5T_NATIVE_UINT32, values.data(), values.size(),
                false);
}

void write_checkpoint(const std::filesystem::path& file, const std::function<void(CheckpointWriter&)>& fill) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  try {
    h5::silence_errors();
    {
      h5::Id id = h5::own(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, temporary,
                          "creating the checkpoint");
      h5::Id links = h5::own(H5Pcreate(H5P_LINK_CREATE), H5Pclose, temporary, "creating link properties");
      h5::check(H5Pset_create_intermediate_group(links.get(), 1), temporary, "setting link properties");
      auto f = std::make_shared<CheckpointFile>(temporary, std::move(id), std::move(links));
      CheckpointWriter root(f, "");
      root.count("format", format_version);
      fill(root);
      h5::check(f->id.close(), temporary, "closing the checkpoint");
    }
    sync_to_disk(temporary);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(fmt::format("{}: replacing the checkpoint failed: {}", file.string(), error.message()));
  }
  sync_to_disk(file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path());
}

// ---------------------------------------------------------------- reading

CheckpointReader::CheckpointReader(std::shared_ptr<CheckpointFile> file, std::string prefix)
    : file_(std::move(file)), prefix_(std::move(prefix)) {}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) {
  h5::silence_errors();
  h5::Id id = h5::own(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, file, "opening the checkpoint");
  file_ = std::make_shared<CheckpointFile>(file, std::move(id), h5::Id(H5I_INVALID_HID, H5Pclose));
  if (const std::uint64_t v = count("format"); v != format_version)
    throw std::runtime_error(
        fmt::format("{}: checkpoint format {} is not this program's ({})", file.string(), v, format_version));
}

CheckpointReader CheckpointReader::section(std::string_view name) const {
  return {file_, full_name(prefix_, name) + "/"};
}

const std::filesystem::path& CheckpointReader::path() const { return file_->path; }

namespace {

// The values of a one-dimensional (or, with scalar, scalar) dataset, converted to T.
template <class T>
std::vector<T> read_values(const CheckpointFile& f, const std::string& name, hid_t mem_type, bool scalar) {
  const std::string what = fmt::format("reading checkpoint entry '{}'", name);
  const h5::Id dataset = h5::own(H5Dopen2(f.id.get(), name.c_str(), H5P_DEFAULT), H5Dclose, f.path, what);
  const h5::Id space = h5::own(H5Dget_space(dataset.get()), H5Sclose, f.path, what);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != (scalar ? 0 : 1))
    throw std::runtime_error(fmt::format("{}: checkpoint entry '{}' is not {}", f.path.string(), name,
                                         scalar ? "a single value" : "an array"));
  std::vector<T> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!values.empty())
    h5::check(H5Dread(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), f.path, what);
  return values;
}

}  // namespace

double CheckpointReader::real(std::string_view name) const {
  return read_values<double>(*file_, full_name(prefix_, name), H5T_NATIVE_DOUBLE, true).front();
}

std::uint64_t CheckpointReader::count(std::string_view name) const {
  return read_values<std::uint64_t>(*file_, full_name(prefix_, name), H5T_NATIVE_UINT64, true).front();
}

std::vector<double> CheckpointReader::reals(std::string_view name) const {
  return read_values<double>(*file_, full_name(prefix_, name), H5T_NATIVE_DOUBLE, false);
}

std::vector<std::uint8_t> CheckpointReader::bytes(std::string_view name) const {
  return read_values<std::uint8_t>(*file_, full_name(prefix_, name), H5T_NATIVE_UINT8, false);
}

std::vector<std::uint32_t> CheckpointReader::ids(std::string_view name) const {
  return read_values<std::uint32_t>(*file_, full_name(prefix_, name), H5T_NATIVE_UINT32, false);
}

}  // namespace gs::io
