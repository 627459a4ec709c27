// Verified checkpoints and what a resume continues from: a damaged, truncated or cut-down checkpoint is
// refused naming what is wrong, the checkpoint replaced is kept as the previous one and a resume falls
// back to it, a state the case does not allow is refused, and so is a case that differs from the
// checkpoint's in any key but those a resume may change.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include "case/case_schema.hpp"
#include "case/resume.hpp"
#include "case/setup.hpp"
#include "io/checkpoint.hpp"
#include "io/output_file.hpp"
#include "sim/state_checkpoint.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = gs::io;

struct Folder {
  fs::path path = fs::temp_directory_path() /
                  ("gravelsph_resume_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
};

const std::string still_water =
    "[case]\nname = \"sw\"\n[geometry]\ntype = \"still_water\"\ntank_length = 0.4\nwater_depth = 0.2\n"
    "tank_height = 0.3\n[numerics]\nparticle_spacing = 0.02\nend_time = 1\n[output]\nsnapshot_interval = 0.5\n";

gs::config::CaseFile case_of(const std::vector<std::string>& overrides = {}) {
  return gs::config::CaseFile::parse(still_water, "sw.toml", gs::case_schema(), overrides);
}

// A run folder as a run of case c leaves it: resolved.toml, and a checkpoint of the set-up state at
// each of the given times (the last one newest).
void run_folder(const fs::path& dir, const gs::config::CaseFile& c, std::initializer_list<double> times) {
  io::replace_file(dir / "resolved.toml", c.resolved_toml());
  const gs::CaseSetup s = gs::set_up(c);
  io::record_case_in_checkpoints(c.resolved_toml());
  for (const double t : times) {
    s.state->time = t;
    io::write_checkpoint(dir / "checkpoint.h5", [&](io::CheckpointWriter& w) {
      io::CheckpointWriter state = w.section("state");
      gs::save_state(state, *s.state);
    });
  }
  io::record_case_in_checkpoints("");
}

double time_of(const fs::path& checkpoint) { return io::CheckpointReader(checkpoint).section("state").real("time"); }

// Overwrites n bytes of the values of dataset `name` in place, as a disk or a stray write would.
void damage(const fs::path& file, const std::string& name, std::size_t n = 64) {
  haddr_t offset = HADDR_UNDEF;
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    offset = H5Dget_offset(d);
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_NE(offset, HADDR_UNDEF) << name;
  std::fstream out(file, std::ios::in | std::ios::out | std::ios::binary);
  out.seekp(static_cast<std::streamoff>(offset));
  const std::string garbage(n, '\x7f');
  out.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(VerifiedCheckpoint, TheCheckpointReplacedIsKeptAsThePreviousOne) {
  Folder dir;
  run_folder(dir.path, case_of(), {0.25, 0.5});
  EXPECT_EQ(time_of(dir.path / "checkpoint.h5"), 0.5);
  EXPECT_EQ(time_of(dir.path / "checkpoint.previous.h5"), 0.25);
}

TEST(VerifiedCheckpoint, ADamagedEntryIsRefusedNamingIt) {
  Folder dir;
  run_folder(dir.path, case_of(), {0.5});
  const fs::path file = dir.path / "checkpoint.h5";
  damage(file, "state/particles/phi");
  const std::string e = error_of([&] { io::verify_checkpoint(file); });
  EXPECT_NE(e.find("'state/particles/phi' does not match its checksum"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { (void)io::CheckpointReader(file).section("state/particles").reals("phi"); })
                .find("does not match its checksum"),
            std::string::npos);
}

TEST(VerifiedCheckpoint, ATruncatedFileIsRefused) {
  Folder dir;
  run_folder(dir.path, case_of(), {0.5});
  const fs::path file = dir.path / "checkpoint.h5";
  fs::resize_file(file, fs::file_size(file) / 2);
  const std::string e = error_of([&] { io::verify_checkpoint(file); });
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
}

TEST(VerifiedCheckpoint, AnEntryRemovedIsNoticed) {
  Folder dir;
  run_folder(dir.path, case_of(), {0.5});
  const fs::path file = dir.path / "checkpoint.h5";
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(f, "state/time", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  const std::string e = error_of([&] { io::verify_checkpoint(file); });
  EXPECT_NE(e.find("entries where it was written with"), std::string::npos) << e;
}

TEST(Resume, FallsBackToThePreviousCheckpointWhenTheNewestIsDamaged) {
  Folder dir;
  const auto c = case_of();
  run_folder(dir.path, c, {0.25, 0.5});
  damage(dir.path / "checkpoint.h5", "state/particles/x");
  const gs::ResumePoint point = gs::choose_checkpoint(dir.path, c);
  EXPECT_EQ(point.checkpoint, dir.path / "checkpoint.previous.h5");
  ASSERT_EQ(point.passed_over.size(), 1u);
  EXPECT_NE(point.passed_over[0].find("state/particles/x"), std::string::npos) << point.passed_over[0];
}

TEST(Resume, FallsBackToThePreviousCheckpointWhenTheNewestIsTruncated) {
  Folder dir;
  const auto c = case_of();
  run_folder(dir.path, c, {0.25, 0.5});
  fs::resize_file(dir.path / "checkpoint.h5", 1000);
  EXPECT_EQ(gs::choose_checkpoint(dir.path, c).checkpoint, dir.path / "checkpoint.previous.h5");
}

TEST(Resume, RefusesWhenNoCheckpointIsGood) {
  Folder dir;
  const auto c = case_of();
  run_folder(dir.path, c, {0.25, 0.5});
  damage(dir.path / "checkpoint.h5", "state/particles/x");
  fs::resize_file(dir.path / "checkpoint.previous.h5", 1000);
  const std::string e = refusal([&] { gs::choose_checkpoint(dir.path, c); });
  EXPECT_NE(e.find("no checkpoint of"), std::string::npos) << e;
  EXPECT_NE(e.find("checkpoint.previous.h5"), std::string::npos) << e;
}

TEST(Resume, RefusesACaseThatDiffersFromTheCheckpointsNamingTheKey) {
  Folder dir;
  run_folder(dir.path, case_of(), {0.5});
  const std::string e =
      refusal([&] { gs::choose_checkpoint(dir.path, case_of({"numerics.particle_spacing=0.01"})); });
  EXPECT_NE(e.find("numerics.particle_spacing = 0.02 in the checkpoint, 0.01 in resolved.toml"), std::string::npos)
      << e;
  EXPECT_NE(e.find("only numerics.end_time and output.checkpoint_interval"), std::string::npos) << e;
}

TEST(Resume, AcceptsAnotherEndTimeAndCheckpointInterval) {
  Folder dir;
  run_folder(dir.path, case_of(), {0.5});
  EXPECT_EQ(gs::choose_checkpoint(dir.path, case_of({"numerics.end_time=3", "output.checkpoint_interval=10"}))
                .checkpoint,
            dir.path / "checkpoint.h5");
}

TEST(Resume, RefusesAStateTheCaseDoesNotAllow) {
  Folder dir;
  const auto c = case_of();
  const gs::CaseSetup s = gs::set_up(c);
  const fs::path file = dir.path / "checkpoint.h5";
  auto with = [&](std::vector<double> gs::ParticleSet::*field, double value) {
    gs::SimState state(s.state->particles, s.state->domain, s.state->fluid, s.state->discretisation, 0.1);
    (state.particles.*field)[3] = value;
    io::write_checkpoint(file, [&](io::CheckpointWriter& w) {
      io::CheckpointWriter section = w.section("state");
      gs::save_state(section, state);
    });
    return error_of([&] { gs::check_checkpoint_state(file); });
  };
  EXPECT_NE(with(&gs::ParticleSet::phi, -4.0).find("particle 3 has phi = -4, where it must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(with(&gs::ParticleSet::rho, std::nan("")).find("rho = nan"), std::string::npos);
  EXPECT_NE(with(&gs::ParticleSet::m, 0.0).find("m = 0, where it must be finite and positive"), std::string::npos);
  EXPECT_EQ(with(&gs::ParticleSet::phi, 1.0), "");
}

TEST(Resume, OnlyTheResumableKeysMayBeSet) {
  Folder dir;
  io::replace_file(dir.path / "resolved.toml", case_of().resolved_toml());
  EXPECT_NO_THROW(gs::resumed_case(dir.path, {"numerics.end_time=2"}));
  const std::string e = refusal([&] { gs::resumed_case(dir.path, {"numerics.cfl=0.2"}); });
  EXPECT_NE(e.find("--set numerics.cfl would change the run"), std::string::npos) << e;
}
