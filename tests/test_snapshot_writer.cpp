#include <fmt/format.h>
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/hdf5_read.hpp"
#include "io/snapshot_writer.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = gs::io;

// Three particles with one field of each kind.
struct Particles {
  std::vector<double> x{0.0, 0.5, 1.25};
  std::vector<double> z{0.1, -0.2, 3.0};
  std::vector<double> rho{1000.0, 1001.5, 999.25};
  std::vector<double> u{1.0, 2.0, -3.0};
  std::vector<double> w{-0.5, 0.0, 0.75};
  std::vector<std::int32_t> kind{0, 1, 2};
  std::vector<std::uint32_t> id{7, 3, 4000000000u};

  io::Snapshot snapshot(double time, std::uint64_t step) const {
    return {time, step, x, z, {{"rho", "kg/m^3", rho}}, {{"velocity", "m/s", u, w}}, {{"kind", kind}}, id};
  }
};

// A string attribute of a dataset.
std::string dataset_attribute(const fs::path& file, const std::string& dataset, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t a = H5Aopen(d, name.c_str(), H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(a, type, text.data());
  H5Tclose(type);
  H5Aclose(a);
  H5Dclose(d);
  H5Fclose(f);
  return text.substr(0, text.find('\0'));
}

// The HDF5 class, size in bytes and signedness of a dataset's elements.
struct ElementType {
  H5T_class_t type_class;
  std::size_t size;
  H5T_sign_t sign;
};

ElementType element_type(const fs::path& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t type = H5Dget_type(d);
  const ElementType t{H5Tget_class(type), H5Tget_size(type), H5Tget_sign(type)};
  H5Tclose(type);
  H5Dclose(d);
  H5Fclose(f);
  return t;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// All first capture groups of pattern in text.
std::vector<std::string> captures(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  std::vector<std::string> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    found.push_back((*it)[1].str());
  return found;
}

double to_double(const std::string& text) {
  double value = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

class SnapshotWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / fmt::format("gravelsph_snapshot_{}_{}", test, std::random_device{}());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path dir_;
  Particles particles_;
};

TEST_F(SnapshotWriter, RoundTripsPositionsAndFields) {
  io::SnapshotWriter writer(dir_, "case");
  const fs::path file = writer.write(particles_.snapshot(0.0, 0));

  EXPECT_EQ(file, dir_ / "particles_000000.h5");
  const io::H5Data position = io::read_dataset(file, "position");
  EXPECT_EQ(position.dims, (std::vector<hsize_t>{3, 3}));
  EXPECT_EQ(position.values, (std::vector<double>{0.0, 0.0, 0.1, 0.5, 0.0, -0.2, 1.25, 0.0, 3.0}));
  EXPECT_EQ(io::read_dataset(file, "rho").values, particles_.rho);
  const io::H5Data velocity = io::read_dataset(file, "velocity");
  EXPECT_EQ(velocity.dims, (std::vector<hsize_t>{3, 3}));
  EXPECT_EQ(velocity.values, (std::vector<double>{1.0, 0.0, -0.5, 2.0, 0.0, 0.0, -3.0, 0.0, 0.75}));
  EXPECT_EQ(io::read_dataset(file, "kind").values, (std::vector<double>{0.0, 1.0, 2.0}));
}

TEST_F(SnapshotWriter, StoresTimeAndStepAsRootAttributes) {
  io::SnapshotWriter writer(dir_, "case");
  const fs::path file = writer.write(particles_.snapshot(0.1, 1234));

  EXPECT_EQ(io::read_root_attribute_double(file, "time"), 0.1);
  EXPECT_EQ(io::read_root_attribute_double(file, "step"), 1234.0);
}

TEST_F(SnapshotWriter, StoresUnitsAsAttributes) {
  io::SnapshotWriter writer(dir_, "case");
  const fs::path file = writer.write(particles_.snapshot(0.0, 0));

  EXPECT_EQ(io::read_dataset(file, "position").unit, "m");
  EXPECT_EQ(io::read_dataset(file, "rho").unit, "kg/m^3");
  EXPECT_EQ(io::read_dataset(file, "velocity").unit, "m/s");
  EXPECT_EQ(io::read_dataset(file, "kind").unit, "");
}

TEST_F(SnapshotWriter, StoresParticleIdsAsUnsigned32BitIntegersThatTheIndexLists) {
  io::SnapshotWriter writer(dir_, "case");
  const fs::path file = writer.write(particles_.snapshot(0.0, 0));

  EXPECT_EQ(io::read_dataset(file, "id").values, (std::vector<double>{7.0, 3.0, 4000000000.0}));
  const ElementType t = element_type(file, "id");
  EXPECT_EQ(t.type_class, H5T_INTEGER);
  EXPECT_EQ(t.size, 4u);
  EXPECT_EQ(t.sign, H5T_SGN_NONE);
  const std::string xdmf = read_text(writer.xdmf_path());
  EXPECT_NE(xdmf.find(R"(<Attribute Name="id" AttributeType="Scalar" Center="Node">)"), std::string::npos) << xdmf;
  EXPECT_NE(xdmf.find(R"(NumberType="UInt" Precision="4" Format="HDF">particles_000000.h5:/id<)"), std::string::npos)
      << xdmf;
}

TEST_F(SnapshotWriter, StoresTheUnitOfTimeAndTheProgramVersion) {
  io::SnapshotWriter writer(dir_, "case");
  const fs::path file = writer.write(particles_.snapshot(0.1, 1234));

  EXPECT_EQ(io::read_root_attribute_string(file, "time_unit"), "s");
  EXPECT_EQ(io::read_root_attribute_string(file, "gravelsph_version"), GRAVELSPH_VERSION);
}

TEST_F(SnapshotWriter, VectorsSayTheyAreXyzRowsWithYZero) {
  io::SnapshotWriter writer(dir_, "case");
  const fs::path file = writer.write(particles_.snapshot(0.0, 0));

  for (const char* name : {"position", "velocity"})
    EXPECT_EQ(dataset_attribute(file, name, "components"), "x, y, z with y = 0: the flow is in the x-z plane");
}

TEST_F(SnapshotWriter, StoresCaseText) {
  const std::string case_text = "[case]\nname = \"dam break\"\n# rho0 = 1000 kg/m\u00b3\n";
  io::SnapshotWriter writer(dir_, case_text);
  const fs::path first = writer.write(particles_.snapshot(0.0, 0));
  const fs::path second = writer.write(particles_.snapshot(0.5, 10));

  EXPECT_EQ(io::read_string_dataset(first, "case"), case_text);
  EXPECT_EQ(io::read_string_dataset(second, "case"), case_text);
}

TEST_F(SnapshotWriter, StoresKindLegend) {
  io::SnapshotWriter writer(dir_, "case");
  writer.set_kind_legend("0=fluid 1=wall 2=inflow 3=outflow");
  const fs::path file = writer.write(particles_.snapshot(0.0, 0));

  EXPECT_EQ(io::read_root_attribute_string(file, "kind_legend"), "0=fluid 1=wall 2=inflow 3=outflow");
}

TEST_F(SnapshotWriter, XdmfListsEverySnapshotWithTime) {
  const std::vector<double> times{0.0, 0.1, 1.0 / 3.0};
  io::SnapshotWriter writer(dir_, "case");
  for (std::size_t i = 0; i < times.size(); ++i) writer.write(particles_.snapshot(times[i], 10 * i));

  EXPECT_EQ(writer.count(), times.size());
  const std::string xdmf = read_text(dir_ / "particles.xdmf");
  EXPECT_NE(xdmf.find("<Xdmf Version=\"2.0\">"), std::string::npos);
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(captures(xdmf, R"((GridType="Uniform"))").size(), times.size());
  std::vector<double> listed_times;
  for (const auto& t : captures(xdmf, R"re(<Time Value="([^"]+)"/>)re")) listed_times.push_back(to_double(t));
  EXPECT_EQ(listed_times, times);
  EXPECT_EQ(captures(xdmf, R"(>([^<>]+):/position<)"),
            (std::vector<std::string>{"particles_000000.h5", "particles_000001.h5", "particles_000002.h5"}));
  EXPECT_EQ(captures(xdmf, R"re(NumberOfElements="(\d+)")re"), (std::vector<std::string>{"3", "3", "3"}));
}

TEST_F(SnapshotWriter, EmptySetIsValid) {
  io::SnapshotWriter writer(dir_, "case");
  const io::Snapshot empty{2.0, 7, {}, {}, {{"rho", "kg/m^3", {}}}, {{"velocity", "m/s", {}, {}}}, {{"kind", {}}}, {}};
  const fs::path file = writer.write(empty);

  const io::H5Data position = io::read_dataset(file, "position");
  EXPECT_EQ(position.dims, (std::vector<hsize_t>{0, 3}));
  EXPECT_TRUE(position.values.empty());
  EXPECT_EQ(io::read_dataset(file, "rho").dims, (std::vector<hsize_t>{0}));
  EXPECT_EQ(io::read_dataset(file, "kind").dims, (std::vector<hsize_t>{0}));
  EXPECT_EQ(io::read_root_attribute_double(file, "time"), 2.0);
  EXPECT_EQ(io::list_snapshots(writer.xdmf_path()), (std::vector<std::pair<double, fs::path>>{{2.0, file}}));
  // ParaView's Xdmf 2 reader rejects zero-size arrays, so the index must not contain any.
  EXPECT_EQ(read_text(writer.xdmf_path()).find("Dimensions=\"0"), std::string::npos);
}

TEST_F(SnapshotWriter, UnwritableDirectoryThrows) {
  // Root may write into read-only directories, so the directory vanishes instead.
  io::SnapshotWriter writer(dir_, "case");
  fs::remove_all(dir_);
  try {
    writer.write(particles_.snapshot(0.0, 0));
    FAIL() << "write into a missing directory succeeded";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find((dir_ / "particles_000000.h5").string()), std::string::npos)
        << error.what();
  }
}

TEST_F(SnapshotWriter, MissingDirectoryIsRejected) {
  EXPECT_THROW(io::SnapshotWriter(dir_ / "missing", "case"), std::runtime_error);
}

TEST_F(SnapshotWriter, MismatchedFieldLengthIsRejected) {
  io::SnapshotWriter writer(dir_, "case");
  io::Snapshot s = particles_.snapshot(0.0, 0);
  s.scalars.front().values = std::span<const double>(particles_.rho).first(2);

  EXPECT_THROW(writer.write(s), std::invalid_argument);
}

TEST_F(SnapshotWriter, ListSnapshotsReturnsTimesAndFiles) {
  io::SnapshotWriter writer(dir_, "case");
  writer.write(particles_.snapshot(0.0, 0));
  writer.write(particles_.snapshot(0.25, 5));
  const std::vector<std::pair<double, fs::path>> expected{{0.0, dir_ / "particles_000000.h5"},
                                                          {0.25, dir_ / "particles_000001.h5"}};

  EXPECT_EQ(io::list_snapshots(dir_), expected);
  EXPECT_EQ(io::list_snapshots(writer.xdmf_path()), expected);
}

}  // namespace
