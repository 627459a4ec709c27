// A write that fails (a full disk, here a file-size limit of the process, RLIMIT_FSIZE, or /dev/full)
// throws naming the file and the system's reason, and damages nothing already written: a CSV table
// ends with its last whole row, a replaced file is as it was, a snapshot leaves neither a file nor an
// index entry, a checkpoint leaves the checkpoints in place, and HDF5 holds no file open afterwards.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/output_file.hpp"
#include "io/snapshot_writer.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = gs::io;

struct Folder {
  fs::path path = fs::temp_directory_path() /
                  ("gravelsph_failed_writes_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
                   std::to_string(::getpid()));
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
};

// While it lives, no file of this process can grow beyond `bytes` (a write past it fails with EFBIG,
// "File too large", as a full disk fails with ENOSPC).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }

 private:
  rlimit saved_{};
  void (*previous_)(int) = nullptr;
};

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The HDF5 files this process has open (every one it created, in memory or not).
ssize_t open_hdf5_files() { return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE); }

std::string failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::WriteFailed& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FailedWrite, NamesTheFileAndTheReason) {
  io::OutputFile full("/dev/full", io::OutputFile::Mode::Append);
  const std::string e = failure([&] { full.write("a row\n"); });
  EXPECT_NE(e.find("/dev/full"), std::string::npos) << e;
  EXPECT_NE(e.find("No space left on device"), std::string::npos) << e;
}

TEST(FailedWrite, LeavesTheCsvTableEndingWithItsLastWholeRow) {
  Folder dir;
  const fs::path file = dir.path / "diagnostics.csv";
  std::string e;
  {
    io::CsvWriter csv(file, {"time [s]", "a [m]", "b [m]"});
    const FileSizeLimit limit(1000);
    e = failure([&] {
      for (int k = 0; k < 1000; ++k) csv.row({k * 0.1, 1.0 / 3.0, 2.0 / 7.0});
    });
  }
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  EXPECT_NE(e.find("File too large"), std::string::npos) << e;
  const std::string text = read(file);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the table ends with a row cut short";
  std::istringstream lines(text);
  int rows = 0;
  for (std::string line; std::getline(lines, line); ++rows)
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << "row " << rows << ": " << line;
  EXPECT_GT(rows, 10);
}

TEST(FailedWrite, LeavesAReplacedFileAsItWas) {
  Folder dir;
  const fs::path file = dir.path / "summary.toml";
  io::replace_file(file, "steps = 1\n");
  {
    const FileSizeLimit limit(100);
    const std::string e = failure([&] { io::replace_file(file, std::string(1000, '#')); });
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  }
  EXPECT_EQ(read(file), "steps = 1\n");
  EXPECT_FALSE(fs::exists(dir.path / "summary.toml.tmp"));
}

TEST(FailedWrite, LeavesNoSnapshotAndTheIndexAsItWas) {
  Folder dir;
  std::vector<double> x(2000, 0.5), z(2000, 0.25);
  io::SnapshotWriter writer(dir.path, "case");
  writer.write({0.0, 0, x, z, {{"rho", "kg/m^3", x}}, {}, {}});
  const std::string index = read(writer.xdmf_path());
  {
    const FileSizeLimit limit(20000);  // less than a snapshot of 2000 particles
    const std::string e = failure([&] { writer.write({0.1, 1, x, z, {{"rho", "kg/m^3", x}}, {}, {}}); });
    EXPECT_NE(e.find("particles_000001.h5"), std::string::npos) << e;
  }
  EXPECT_FALSE(fs::exists(dir.path / "particles_000001.h5"));
  EXPECT_FALSE(fs::exists(dir.path / "particles_000001.h5.tmp"));
  EXPECT_EQ(read(writer.xdmf_path()), index);
  EXPECT_EQ(writer.count(), 1u);
  EXPECT_EQ(open_hdf5_files(), 0) << "a file left open in HDF5 would be closed, and fail, at exit";
}

TEST(FailedWrite, LeavesTheCheckpointsInPlace) {
  Folder dir;
  const fs::path file = dir.path / "checkpoint.h5";
  const std::vector<double> values(5000, 1.5);
  auto write = [&](double time) {
    io::write_checkpoint(file, [&](io::CheckpointWriter& w) {
      w.real("time", time);
      w.reals("values", values);
    });
  };
  write(1.0);
  write(2.0);
  {
    const FileSizeLimit limit(20000);  // less than a checkpoint
    const std::string e = failure([&] { write(3.0); });
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  }
  EXPECT_EQ(io::CheckpointReader(file).real("time"), 2.0);
  EXPECT_EQ(io::CheckpointReader(io::previous_checkpoint(file)).real("time"), 1.0);
  EXPECT_FALSE(fs::exists(dir.path / "checkpoint.h5.tmp"));
  EXPECT_EQ(open_hdf5_files(), 0);
}
