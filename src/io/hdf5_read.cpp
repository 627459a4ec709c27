#include "io/hdf5_read.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace gs::io {

namespace h5 {

herr_t Id::close() noexcept {
  if (id_ < 0) return 0;
  const herr_t status = closer_(id_);
  id_ = H5I_INVALID_HID;
  return status;
}

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {

// Description of the innermost entry of the current HDF5 error stack.
std::string innermost_error() {
  std::string cause;
  const auto take_first = [](unsigned n, const H5E_error2_t* entry, void* out) -> herr_t {
    if (n == 0 && entry->desc != nullptr) *static_cast<std::string*>(out) = entry->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_first, &cause);
  H5Eclear2(H5E_DEFAULT);
  return cause;
}

}  // namespace

void fail(const std::filesystem::path& file, std::string_view what) {
  const std::string cause = innermost_error();
  std::string message = fmt::format("{}: {} failed", file.string(), what);
  if (!cause.empty()) message += fmt::format(" (HDF5: {})", cause);
  throw std::runtime_error(message);
}

herr_t check(herr_t status, const std::filesystem::path& file, std::string_view what) {
  if (status < 0) fail(file, what);
  return status;
}

Id own(hid_t id, Id::Closer closer, const std::filesystem::path& file, std::string_view what) {
  if (id < 0) fail(file, what);
  return Id(id, closer);
}

Id create_in_memory(const std::filesystem::path& file) {
  const Id access = own(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, file, "creating file access properties");
  check(H5Pset_fapl_core(access.get(), std::size_t{1} << 20, 0), file, "choosing the in-memory driver");
  // A name of its own, so that it never meets a file of the same name open for reading.
  const std::string name = file.string() + " (in memory)";
  return own(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose, file, "creating the file");
}

std::vector<std::byte> image(hid_t file_id, const std::filesystem::path& file) {
  check(H5Fflush(file_id, H5F_SCOPE_GLOBAL), file, "completing the file");
  const ssize_t size = H5Fget_file_image(file_id, nullptr, 0);
  if (size < 0) fail(file, "sizing the file's image");
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file_id, bytes.data(), bytes.size()) != size) fail(file, "taking the file's image");
  return bytes;
}

}  // namespace h5

namespace {

using std::filesystem::path;

h5::Id open_file(const path& file) {
  h5::silence_errors();
  return h5::own(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, file, "opening the file");
}

h5::Id open_dataset(hid_t f, const std::string& name, const path& file) {
  return h5::own(H5Dopen2(f, name.c_str(), H5P_DEFAULT), H5Dclose, file, fmt::format("opening dataset '{}'", name));
}

h5::Id open_root_attribute(hid_t f, const std::string& name, const path& file) {
  return h5::own(H5Aopen(f, name.c_str(), H5P_DEFAULT), H5Aclose, file,
                 fmt::format("opening root attribute '{}'", name));
}

std::size_t point_count(hid_t space, const path& file, std::string_view what) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) h5::fail(file, fmt::format("querying the size of {}", what));
  return static_cast<std::size_t>(n);
}

void require_single_value(hid_t space, const path& file, std::string_view what) {
  if (point_count(space, file, what) != 1)
    throw std::runtime_error(fmt::format("{}: {} is not a single value", file.string(), what));
}

std::vector<hsize_t> dims_of(hid_t space, const path& file, std::string_view what) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) h5::fail(file, fmt::format("querying the rank of {}", what));
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  h5::check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), file,
            fmt::format("querying the dimensions of {}", what));
  return dims;
}

// Reads one fixed- or variable-length string; read(mem_type, buffer) performs the
// H5Dread / H5Aread of the caller's object.
template <class Read>
std::string read_string(hid_t file_type, const path& file, const std::string& what, Read read) {
  if (H5Tget_class(file_type) != H5T_STRING)
    throw std::runtime_error(fmt::format("{}: {} is not a string", file.string(), what));
  const h5::Id mem_type = h5::own(H5Tcopy(file_type), H5Tclose, file, "copying the type of " + what);
  const std::string reading = "reading " + what;
  if (h5::check(H5Tis_variable_str(mem_type.get()), file, reading) > 0) {
    char* text = nullptr;
    h5::check(read(mem_type.get(), static_cast<void*>(&text)), file, reading);
    std::string result = text != nullptr ? text : "";
    H5free_memory(text);
    return result;
  }
  std::string buffer(H5Tget_size(mem_type.get()), '\0');
  h5::check(read(mem_type.get(), static_cast<void*>(buffer.data())), file, reading);
  return buffer.substr(0, buffer.find('\0'));
}

std::string read_string_attribute(hid_t attribute, const path& file, const std::string& what) {
  const h5::Id space = h5::own(H5Aget_space(attribute), H5Sclose, file, "querying " + what);
  require_single_value(space.get(), file, what);
  const h5::Id type = h5::own(H5Aget_type(attribute), H5Tclose, file, "querying the type of " + what);
  return read_string(type.get(), file, what,
                     [attribute](hid_t mem_type, void* buffer) { return H5Aread(attribute, mem_type, buffer); });
}

std::string read_unit(hid_t dataset, const std::string& name, const path& file) {
  const std::string what = fmt::format("attribute 'unit' of '{}'", name);
  if (h5::check(H5Aexists(dataset, "unit"), file, "looking up " + what) == 0) return {};
  const h5::Id attribute = h5::own(H5Aopen(dataset, "unit", H5P_DEFAULT), H5Aclose, file, "opening " + what);
  return read_string_attribute(attribute.get(), file, what);
}

}  // namespace

H5Data read_dataset(const path& file, const std::string& name) {
  const h5::Id f = open_file(file);
  const h5::Id dataset = open_dataset(f.get(), name, file);
  const std::string what = fmt::format("dataset '{}'", name);
  const h5::Id space = h5::own(H5Dget_space(dataset.get()), H5Sclose, file, "querying " + what);
  H5Data data;
  data.dims = dims_of(space.get(), file, what);
  data.values.resize(point_count(space.get(), file, what));
  if (!data.values.empty())
    h5::check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.values.data()), file,
              "reading " + what);
  data.unit = read_unit(dataset.get(), name, file);
  return data;
}

std::string read_string_dataset(const path& file, const std::string& name) {
  const h5::Id f = open_file(file);
  const h5::Id dataset = open_dataset(f.get(), name, file);
  const std::string what = fmt::format("dataset '{}'", name);
  const h5::Id space = h5::own(H5Dget_space(dataset.get()), H5Sclose, file, "querying " + what);
  require_single_value(space.get(), file, what);
  const h5::Id type = h5::own(H5Dget_type(dataset.get()), H5Tclose, file, "querying the type of " + what);
  const hid_t d = dataset.get();
  return read_string(type.get(), file, what, [d](hid_t mem_type, void* buffer) {
    return H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  });
}

double read_root_attribute_double(const path& file, const std::string& name) {
  const h5::Id f = open_file(file);
  const h5::Id attribute = open_root_attribute(f.get(), name, file);
  const std::string what = fmt::format("root attribute '{}'", name);
  const h5::Id space = h5::own(H5Aget_space(attribute.get()), H5Sclose, file, "querying " + what);
  require_single_value(space.get(), file, what);
  double value = 0.0;
  h5::check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), file, "reading " + what);
  return value;
}

std::string read_root_attribute_string(const path& file, const std::string& name) {
  const h5::Id f = open_file(file);
  const h5::Id attribute = open_root_attribute(f.get(), name, file);
  return read_string_attribute(attribute.get(), file, fmt::format("root attribute '{}'", name));
}

}  // namespace gs::io
