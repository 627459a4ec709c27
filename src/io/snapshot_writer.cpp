#include "io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "io/counted.hpp"
#include "io/hdf5_read.hpp"
#include "io/output_file.hpp"
#include "io/program_version.hpp"

namespace gs::io {

namespace {

using std::filesystem::path;

// ---------------------------------------------------------------- validation

bool is_plain_name(std::string_view name) {
  const auto plain = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-';
  };
  return !name.empty() && std::all_of(name.begin(), name.end(), plain);
}

void require_size(std::size_t size, std::size_t n, std::string_view what) {
  if (size != n) throw std::invalid_argument(fmt::format("snapshot: {} has {} values for {} particles", what, size, n));
}

// Checks names are plain, unique and not reserved.
void require_field_names(const Snapshot& s) {
  std::set<std::string_view> seen{"position", "id", "case"};
  const auto add = [&seen](const std::string& name) {
    if (!is_plain_name(name) || !seen.insert(name).second)
      throw std::invalid_argument(
          fmt::format("snapshot: field name '{}' is reserved, repeated or not of [A-Za-z0-9_.-]", name));
  };
  for (const auto& f : s.scalars) add(f.name);
  for (const auto& f : s.vectors) add(f.name);
  for (const auto& f : s.ints) add(f.name);
}

// Returns the particle count after checking the snapshot is consistent.
std::size_t validated_size(const Snapshot& s) {
  if (!std::isfinite(s.time)) throw std::invalid_argument("snapshot: time is not finite");
  const std::size_t n = s.x.size();
  require_size(s.z.size(), n, "position z");
  for (const auto& f : s.scalars) require_size(f.values.size(), n, f.name);
  for (const auto& f : s.vectors) {
    require_size(f.x.size(), n, f.name + " x");
    require_size(f.z.size(), n, f.name + " z");
  }
  for (const auto& f : s.ints) require_size(f.values.size(), n, f.name);
  if (!s.id.empty()) require_size(s.id.size(), n, "id");
  require_field_names(s);
  return n;
}

// ---------------------------------------------------------------- HDF5 output

constexpr const char* vector_components = "x, y, z with y = 0: the flow is in the x-z plane";

// (x, z) pairs as rows (x, 0, z).
std::vector<double> as_xyz(std::span<const double> x, std::span<const double> z) {
  std::vector<double> xyz(3 * x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 2] = z[i];
  }
  return xyz;
}

// One snapshot file being written, built in memory and written out whole by close(); every failure
// throws naming the file.
class H5Output {
 public:
  explicit H5Output(path file) : file_(std::move(file)), id_(h5::create_in_memory(file_)) {}

  void write_text(const std::string& name, const std::string& text) {
    const h5::Id type = string_type(text);
    write_dataset(name, "", type.get(), type.get(), {}, text.c_str());
  }

  void write_doubles(const std::string& name, const std::string& unit, std::vector<hsize_t> dims,
                     const double* values) {
    write_dataset(name, unit, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, std::move(dims), values);
  }

  // An N x 3 dataset of (x, 0, z) rows, saying so in its "components" attribute.
  void write_vectors(const std::string& name, const std::string& unit, std::span<const double> x,
                     std::span<const double> z) {
    write_dataset(name, unit, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {x.size(), 3}, as_xyz(x, z).data(), vector_components);
  }

  void write_ints(const std::string& name, std::span<const std::int32_t> values) {
    write_dataset(name, "", H5T_STD_I32LE, H5T_NATIVE_INT32, {values.size()}, values.data());
  }

  void write_ids(const std::string& name, std::span<const std::uint32_t> values) {
    write_dataset(name, "", H5T_STD_U32LE, H5T_NATIVE_UINT32, {values.size()}, values.data());
  }

  void write_root_attribute(const std::string& name, double value) {
    write_attribute(id_.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
  }

  void write_root_attribute(const std::string& name, std::uint64_t value) {
    write_attribute(id_.get(), name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
  }

  void write_root_attribute(const std::string& name, const std::string& text) {
    write_string_attribute(id_.get(), name, text);
  }

  void close() {
    const std::vector<std::byte> bytes = h5::image(id_.get(), file_);
    h5::check(id_.close(), file_, "closing the file");
    replace_file(file_, bytes);
  }

 private:
  // Fixed-length, NUL-terminated UTF-8 string type holding text.
  h5::Id string_type(const std::string& text) const {
    h5::Id type = h5::own(H5Tcopy(H5T_C_S1), H5Tclose, file_, "creating a string type");
    h5::check(H5Tset_size(type.get(), text.size() + 1), file_, "sizing a string type");
    h5::check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file_, "setting a string character set");
    return type;
  }

  // Scalar dataspace for an empty dims, simple dataspace otherwise.
  h5::Id dataspace(const std::vector<hsize_t>& dims) const {
    const hid_t space =
        dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    return h5::own(space, H5Sclose, file_, "creating a dataspace");
  }

  void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t mem_type, const void* value) {
    const std::string what = fmt::format("attribute '{}'", name);
    const h5::Id space = dataspace({});
    const h5::Id attribute = h5::own(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                                     H5Aclose, file_, "creating " + what);
    h5::check(H5Awrite(attribute.get(), mem_type, value), file_, "writing " + what);
  }

  void write_string_attribute(hid_t object, const std::string& name, const std::string& text) {
    const h5::Id type = string_type(text);
    write_attribute(object, name, type.get(), type.get(), text.c_str());
  }

  // Creates dataset name with a "unit" attribute and, when given, a "components" one; data may be
  // null when it has no elements.
  void write_dataset(const std::string& name, const std::string& unit, hid_t file_type, hid_t mem_type,
                     std::vector<hsize_t> dims, const void* data, std::string_view components = {}) {
    const std::string what = fmt::format("dataset '{}'", name);
    const h5::Id space = dataspace(dims);
    const h5::Id dataset =
        h5::own(H5Dcreate2(id_.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose, file_, "creating " + what);
    if (H5Sget_simple_extent_npoints(space.get()) > 0)
      h5::check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file_, "writing " + what);
    write_string_attribute(dataset.get(), "unit", unit);
    if (!components.empty()) write_string_attribute(dataset.get(), "components", std::string(components));
  }

  path file_;
  h5::Id id_;
};

void write_h5(const path& file, const Snapshot& s, std::size_t n, const std::string& case_text,
              const std::string& kind_legend) {
  h5::silence_errors();
  H5Output out(file);
  out.write_text("case", case_text);
  out.write_vectors("position", "m", s.x, s.z);
  for (const auto& f : s.scalars) out.write_doubles(f.name, f.unit, {n}, f.values.data());
  for (const auto& f : s.vectors) out.write_vectors(f.name, f.unit, f.x, f.z);
  for (const auto& f : s.ints) out.write_ints(f.name, f.values);
  if (!s.id.empty()) out.write_ids("id", s.id);
  out.write_root_attribute("time", s.time);
  out.write_root_attribute("time_unit", std::string("s"));
  out.write_root_attribute("step", s.step);
  out.write_root_attribute("gravelsph_version", std::string(program_version()));
  if (!program_commit().empty()) out.write_root_attribute("gravelsph_commit", std::string(program_commit()));
  if (!kind_legend.empty()) out.write_root_attribute("kind_legend", kind_legend);
  out.close();
}

// ---------------------------------------------------------------- XDMF output

std::string data_item(std::string_view dims, std::string_view number_type, int precision, std::string_view reference) {
  return fmt::format(R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}</DataItem>)", dims,
                     number_type, precision, reference);
}

std::string attribute(std::string_view name, std::string_view type, std::string_view item) {
  return fmt::format(
      "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n"
      "          {}\n"
      "        </Attribute>\n",
      name, type, item);
}

std::string grid_start(std::string_view name, std::string_view grid_type, double time) {
  return fmt::format("      <Grid Name=\"{}\" {}>\n        <Time Value=\"{}\"/>\n", name, grid_type, time);
}

// ParaView's Xdmf 2 reader fails on zero-size arrays (and crashes on a Uniform
// grid without geometry), so an empty snapshot is an empty spatial collection.
std::string render_empty_grid(std::string_view name, double time) {
  return grid_start(name, R"(GridType="Collection" CollectionType="Spatial")", time) + "      </Grid>\n";
}

// The <Grid> of snapshot name (file name.h5); times use the shortest exactly
// round-tripping form.
std::string render_grid(const std::string& name, const Snapshot& s, std::size_t n) {
  if (n == 0) return render_empty_grid(name, s.time);
  const std::string scalar_dims = fmt::format("{}", n);
  const std::string vector_dims = fmt::format("{} 3", n);
  const auto ref = [&name](std::string_view dataset) { return fmt::format("{}.h5:/{}", name, dataset); };
  std::string grid = grid_start(name, R"(GridType="Uniform")", s.time);
  grid += fmt::format(
      "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n"
      "        <Geometry GeometryType=\"XYZ\">\n"
      "          {}\n"
      "        </Geometry>\n",
      n, data_item(vector_dims, "Float", 8, ref("position")));
  for (const auto& f : s.scalars) grid += attribute(f.name, "Scalar", data_item(scalar_dims, "Float", 8, ref(f.name)));
  for (const auto& f : s.vectors) grid += attribute(f.name, "Vector", data_item(vector_dims, "Float", 8, ref(f.name)));
  for (const auto& f : s.ints) grid += attribute(f.name, "Scalar", data_item(scalar_dims, "Int", 4, ref(f.name)));
  if (!s.id.empty()) grid += attribute("id", "Scalar", data_item(scalar_dims, "UInt", 4, ref("id")));
  return grid + "      </Grid>\n";
}

std::string read_text(const path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: opening the file failed", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

double parse_double(const std::string& text, const path& file) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size())
    throw std::runtime_error(fmt::format("{}: time '{}' is not a number", file.string(), text));
  return value;
}

// The name of snapshot k, without its extension.
std::string snapshot_name(const std::string& basename, std::size_t k) { return fmt::format("{}_{:06d}", basename, k); }

path find_xdmf(const path& xdmf_or_dir) {
  if (!std::filesystem::is_directory(xdmf_or_dir)) return xdmf_or_dir;
  std::vector<path> found;
  for (const auto& entry : std::filesystem::directory_iterator(xdmf_or_dir))
    if (entry.path().extension() == ".xdmf") found.push_back(entry.path());
  if (found.size() != 1)
    throw std::runtime_error(
        fmt::format("{}: expected exactly one .xdmf file, found {}", xdmf_or_dir.string(), found.size()));
  return found.front();
}

}  // namespace

SnapshotWriter::SnapshotWriter(path dir, std::string case_text, std::string basename)
    : dir_(std::move(dir)), case_text_(std::move(case_text)), basename_(std::move(basename)) {
  if (!is_plain_name(basename_))
    throw std::invalid_argument(fmt::format("snapshot basename '{}' is not of [A-Za-z0-9_.-]", basename_));
  if (!std::filesystem::is_directory(dir_))
    throw std::runtime_error(fmt::format("{}: snapshot directory does not exist", dir_.string()));
}

path SnapshotWriter::write(const Snapshot& s) {
  const std::size_t n = validated_size(s);
  const std::string name = snapshot_name(basename_, grids_.size());
  const path file = dir_ / (name + ".h5");
  write_h5(file, s, n, case_text_, kind_legend_);
  grids_.push_back(render_grid(name, s, n));
  try {
    write_xdmf();
  } catch (...) {
    grids_.pop_back();
    std::error_code ignored;
    std::filesystem::remove(file, ignored);
    throw;
  }
  return file;
}

void SnapshotWriter::resume(std::size_t count) {
  grids_.clear();
  if (count > 0) {
    const std::string text = read_text(xdmf_path());
    // Each snapshot's <Grid> is one block of write_xdmf()'s, indented six spaces.
    static constexpr std::string_view open = "      <Grid Name=\"", close = "      </Grid>\n";
    for (std::size_t at = text.find(open); at != std::string::npos && grids_.size() < count; at = text.find(open, at)) {
      const std::size_t end = text.find(close, at);
      if (end == std::string::npos) break;
      grids_.push_back(text.substr(at, end + close.size() - at));
      at = end;
    }
    if (grids_.size() < count)
      throw std::runtime_error(fmt::format("{}: lists {}, fewer than the {} of the checkpoint",
                                           xdmf_path().string(), counted(grids_.size(), "snapshot"), count));
  }
  for (std::size_t k = count;; ++k) {
    const path file = dir_ / (snapshot_name(basename_, k) + ".h5");
    if (!std::filesystem::remove(file)) break;
  }
  write_xdmf();
}

void SnapshotWriter::set_kind_legend(std::string legend) { kind_legend_ = std::move(legend); }

std::size_t SnapshotWriter::count() const { return grids_.size(); }

path SnapshotWriter::xdmf_path() const { return dir_ / (basename_ + ".xdmf"); }

void SnapshotWriter::write_xdmf() const {
  std::string text = fmt::format(
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
      "    <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
      basename_);
  for (const auto& grid : grids_) text += grid;
  text += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  replace_file(xdmf_path(), text);
}

std::vector<std::pair<double, path>> list_snapshots(const path& xdmf_or_dir) {
  const path xdmf = find_xdmf(xdmf_or_dir);
  const std::string text = read_text(xdmf);
  // Each snapshot grid is named after its file and starts with its time.
  static const std::regex grid(R"re(<Grid Name="([^"]+)"[^>]*>\s*<Time Value="([^"]+)"/>)re");
  std::vector<std::pair<double, path>> snapshots;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), grid); it != std::sregex_iterator(); ++it)
    snapshots.emplace_back(parse_double((*it)[2].str(), xdmf), xdmf.parent_path() / ((*it)[1].str() + ".h5"));
  return snapshots;
}

}  // namespace gs::io
