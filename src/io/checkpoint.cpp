#include "io/checkpoint.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "io/counted.hpp"
#include "io/hdf5_read.hpp"
#include "io/manifest.hpp"
#include "io/output_file.hpp"

namespace gs::io {

namespace {

// Bumped whenever the content changes, so that a run never resumes from a checkpoint it misreads.
constexpr std::uint64_t format_version = 5;

// The checksums are of the values' little-endian bytes, which are their bytes in memory here.
static_assert(std::endian::native == std::endian::little, "checkpoint checksums assume a little-endian machine");

// CRC-32 (the polynomial of Ethernet and zlib, reflected), table-driven.
constexpr std::array<std::uint32_t, 256> crc_table = [] {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}();

std::uint32_t crc32(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = crc_table[(c ^ bytes[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string full_name(const std::string& prefix, std::string_view name) { return prefix + std::string(name); }

std::string& recorded_case() {
  static std::string text;
  return text;
}

}  // namespace

struct CheckpointFile {
  CheckpointFile(std::filesystem::path p, h5::Id file, h5::Id links)
      : path(std::move(p)), id(std::move(file)), link_properties(std::move(links)) {}
  std::filesystem::path path;
  h5::Id id;
  h5::Id link_properties;  // creates the groups of a name's '/' as needed (writing only)
  std::uint64_t entries = 0;  // written so far
};

// ---------------------------------------------------------------- writing

CheckpointWriter::CheckpointWriter(std::shared_ptr<CheckpointFile> file, std::string prefix)
    : file_(std::move(file)), prefix_(std::move(prefix)) {}

CheckpointWriter CheckpointWriter::section(std::string_view name) const {
  return {file_, full_name(prefix_, name) + "/"};
}

namespace {

// One dataset of n values of `size` bytes each (a scalar dataspace when scalar), of the given file and
// memory types, with the CRC-32 of its values as attribute "crc32".
void write_dataset(CheckpointFile& f, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
                   std::size_t n, std::size_t size, bool scalar) {
  const std::string what = fmt::format("writing checkpoint entry '{}'", name);
  const hsize_t dims[1] = {n};
  const h5::Id space =
      h5::own(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr), H5Sclose, f.path, what);
  const h5::Id dataset = h5::own(
      H5Dcreate2(f.id.get(), name.c_str(), file_type, space.get(), f.link_properties.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, f.path, what);
  if (n > 0) h5::check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), f.path, what);
  const std::uint32_t crc = crc32(data, n * size);
  const h5::Id crc_space = h5::own(H5Screate(H5S_SCALAR), H5Sclose, f.path, what);
  const h5::Id attribute = h5::own(
      H5Acreate2(dataset.get(), "crc32", H5T_STD_U32LE, crc_space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, f.path,
      what);
  h5::check(H5Awrite(attribute.get(), H5T_NATIVE_UINT32, &crc), f.path, what);
  ++f.entries;
}

}  // namespace

void CheckpointWriter::real(std::string_view name, double value) {
  write_dataset(*file_, full_name(prefix_, name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 1, sizeof value, true);
}

void CheckpointWriter::count(std::string_view name, std::uint64_t value) {
  write_dataset(*file_, full_name(prefix_, name), H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, 1, sizeof value, true);
}

void CheckpointWriter::reals(std::string_view name, std::span<const double> values) {
  write_dataset(*file_, full_name(prefix_, name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(),
                sizeof(double), false);
}

void CheckpointWriter::bytes(std::string_view name, std::span<const std::uint8_t> values) {
  write_dataset(*file_, full_name(prefix_, name), H5T_STD_U8LE, H5T_NATIVE_UINT8, values.data(), values.size(), 1,
                false);
}

void CheckpointWriter::ids(std::string_view name, std::span<const std::uint32_t> values) {
  write_dataset(*file_, full_name(prefix_, name), H5T_STD_U32LE, H5T_NATIVE_UINT32, values.data(), values.size(),
                sizeof(std::uint32_t), false);
}

std::filesystem::path previous_checkpoint(const std::filesystem::path& file) {
  return file.parent_path() / (file.stem().string() + ".previous" + file.extension().string());
}

void record_case_in_checkpoints(std::string text) { recorded_case() = std::move(text); }

namespace {

// Keeps the checkpoint in place as the previous one. A hard link leaves file in place meanwhile, so
// that there is a complete checkpoint under its name at every moment; where the file system has no
// hard links, file itself is renamed.
void keep_as_previous(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return;
  const std::filesystem::path previous = previous_checkpoint(file);
  std::filesystem::path linked = previous;
  linked += ".tmp";
  note_written(linked);
  ::unlink(linked.c_str());
  if (::link(file.c_str(), linked.c_str()) == 0)
    rename_file(linked, previous);
  else
    rename_file(file, previous);
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const std::function<void(CheckpointWriter&)>& fill) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  std::vector<std::byte> image;
  {  // the checkpoint built in memory
    h5::silence_errors();
    h5::Id links = h5::own(H5Pcreate(H5P_LINK_CREATE), H5Pclose, file, "creating link properties");
    h5::check(H5Pset_create_intermediate_group(links.get(), 1), file, "setting link properties");
    auto f = std::make_shared<CheckpointFile>(file, h5::create_in_memory(file), std::move(links));
    CheckpointWriter root(f, "");
    root.count("format", format_version);
    const std::string& text = recorded_case();
    if (!text.empty()) root.bytes("case", std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    fill(root);
    root.count("entries", f->entries);
    image = h5::image(f->id.get(), file);
    h5::check(f->id.close(), file, "closing the checkpoint");
  }
  note_written(file);
  note_written(previous_checkpoint(file));
  try {
    OutputFile out(temporary, OutputFile::Mode::Truncate, file);
    out.write(image);
    out.sync();
    out.close();
    try {
      verify_checkpoint(temporary);
    } catch (const std::runtime_error& e) {
      throw WriteFailed(fmt::format("{}: the checkpoint written does not read back as written: {}", file.string(),
                                    e.what()));
    }
    keep_as_previous(file);
    rename_file(temporary, file);
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
}

// ---------------------------------------------------------------- reading

CheckpointReader::CheckpointReader(std::shared_ptr<CheckpointFile> file, std::string prefix)
    : file_(std::move(file)), prefix_(std::move(prefix)) {}

namespace {

std::shared_ptr<CheckpointFile> open_checkpoint(const std::filesystem::path& file) {
  h5::silence_errors();
  h5::Id id = h5::own(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, file, "opening the checkpoint");
  return std::make_shared<CheckpointFile>(file, std::move(id), h5::Id(H5I_INVALID_HID, H5Pclose));
}

// The values of a dataset converted to T, checked against its checksum; with rank 0 or 1 the dataset
// must have that rank (a single value, an array), with -1 any.
template <class T>
std::vector<T> read_values(const CheckpointFile& f, const std::string& name, hid_t mem_type, int rank) {
  const std::string what = fmt::format("reading checkpoint entry '{}'", name);
  const h5::Id dataset = h5::own(H5Dopen2(f.id.get(), name.c_str(), H5P_DEFAULT), H5Dclose, f.path, what);
  const h5::Id space = h5::own(H5Dget_space(dataset.get()), H5Sclose, f.path, what);
  if (rank >= 0 && H5Sget_simple_extent_ndims(space.get()) != rank)
    throw std::runtime_error(fmt::format("{}: checkpoint entry '{}' is not {}", f.path.string(), name,
                                         rank == 0 ? "a single value" : "an array"));
  const h5::Id type = h5::own(H5Dget_type(dataset.get()), H5Tclose, f.path, what);
  if (H5Tget_size(type.get()) != sizeof(T))
    throw std::runtime_error(fmt::format("{}: checkpoint entry '{}' holds values of {}, not {}", f.path.string(),
                                         name, counted(H5Tget_size(type.get()), "byte"), sizeof(T)));
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) h5::fail(f.path, what);
  std::vector<T> values(static_cast<std::size_t>(n));
  if (!values.empty())
    h5::check(H5Dread(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), f.path, what);
  if (h5::check(H5Aexists(dataset.get(), "crc32"), f.path, what) == 0)
    throw std::runtime_error(fmt::format("{}: checkpoint entry '{}' has no checksum", f.path.string(), name));
  const h5::Id attribute = h5::own(H5Aopen(dataset.get(), "crc32", H5P_DEFAULT), H5Aclose, f.path, what);
  std::uint32_t stored = 0;
  h5::check(H5Aread(attribute.get(), H5T_NATIVE_UINT32, &stored), f.path, what);
  if (crc32(values.data(), values.size() * sizeof(T)) != stored)
    throw std::runtime_error(
        fmt::format("{}: checkpoint entry '{}' does not match its checksum: the file is damaged", f.path.string(), name));
  return values;
}

// The names of every dataset in the file.
std::vector<std::string> dataset_names(const CheckpointFile& f) {
  std::vector<std::string> names;
  const auto visit = [](hid_t group, const char* name, const H5L_info_t*, void* out) -> herr_t {
    const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
    if (object < 0) return -1;
    const bool dataset = H5Iget_type(object) == H5I_DATASET;
    H5Oclose(object);
    if (dataset) static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  h5::check(H5Lvisit(f.id.get(), H5_INDEX_NAME, H5_ITER_NATIVE, visit, &names), f.path, "listing the entries");
  return names;
}

// Reads one dataset whatever its type (the types a checkpoint holds), checking its checksum.
void read_any(const CheckpointFile& f, const std::string& name) {
  const h5::Id dataset =
      h5::own(H5Dopen2(f.id.get(), name.c_str(), H5P_DEFAULT), H5Dclose, f.path, "opening entry '" + name + "'");
  const h5::Id type = h5::own(H5Dget_type(dataset.get()), H5Tclose, f.path, "reading entry '" + name + "'");
  const H5T_class_t kind = H5Tget_class(type.get());
  const std::size_t size = H5Tget_size(type.get());
  if (kind == H5T_FLOAT && size == 8)
    read_values<double>(f, name, H5T_NATIVE_DOUBLE, -1);
  else if (kind == H5T_INTEGER && size == 8)
    read_values<std::uint64_t>(f, name, H5T_NATIVE_UINT64, -1);
  else if (kind == H5T_INTEGER && size == 4)
    read_values<std::uint32_t>(f, name, H5T_NATIVE_UINT32, -1);
  else if (kind == H5T_INTEGER && size == 1)
    read_values<std::uint8_t>(f, name, H5T_NATIVE_UINT8, -1);
  else
    throw std::runtime_error(
        fmt::format("{}: checkpoint entry '{}' is of a type no checkpoint holds", f.path.string(), name));
}

void require_format(const CheckpointFile& f) {
  const std::uint64_t v = read_values<std::uint64_t>(f, "format", H5T_NATIVE_UINT64, 0).front();
  if (v != format_version)
    throw std::runtime_error(
        fmt::format("{}: checkpoint format {} is not this program's ({})", f.path.string(), v, format_version));
}

}  // namespace

void verify_checkpoint(const std::filesystem::path& file) {
  const auto f = open_checkpoint(file);
  require_format(*f);
  const std::vector<std::string> names = dataset_names(*f);
  const std::uint64_t entries = read_values<std::uint64_t>(*f, "entries", H5T_NATIVE_UINT64, 0).front();
  if (names.size() != entries + 1)
    throw std::runtime_error(fmt::format("{}: the checkpoint holds {} where it was written with {}", file.string(),
                                         counted(names.size() - 1, "entry", "entries"), entries));
  for (const auto& name : names) read_any(*f, name);
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : file_(open_checkpoint(file)) {
  require_format(*file_);
}

CheckpointReader CheckpointReader::section(std::string_view name) const {
  return {file_, full_name(prefix_, name) + "/"};
}

const std::filesystem::path& CheckpointReader::path() const { return file_->path; }

double CheckpointReader::real(std::string_view name) const {
  return read_values<double>(*file_, full_name(prefix_, name), H5T_NATIVE_DOUBLE, 0).front();
}

std::uint64_t CheckpointReader::count(std::string_view name) const {
  return read_values<std::uint64_t>(*file_, full_name(prefix_, name), H5T_NATIVE_UINT64, 0).front();
}

std::vector<double> CheckpointReader::reals(std::string_view name) const {
  return read_values<double>(*file_, full_name(prefix_, name), H5T_NATIVE_DOUBLE, 1);
}

std::vector<std::uint8_t> CheckpointReader::bytes(std::string_view name) const {
  return read_values<std::uint8_t>(*file_, full_name(prefix_, name), H5T_NATIVE_UINT8, 1);
}

std::string CheckpointReader::text(std::string_view name) const {
  const std::vector<std::uint8_t> b = bytes(name);
  return {b.begin(), b.end()};
}

bool CheckpointReader::has(std::string_view name) const {
  const std::string full = full_name(prefix_, name);
  // Each group on the way must exist before the link to the next can be looked up.
  for (std::size_t slash = full.find('/'); slash != std::string::npos; slash = full.find('/', slash + 1))
    if (H5Lexists(file_->id.get(), full.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file_->id.get(), full.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::uint32_t> CheckpointReader::ids(std::string_view name) const {
  return read_values<std::uint32_t>(*file_, full_name(prefix_, name), H5T_NATIVE_UINT32, 1);
}

}  // namespace gs::io
