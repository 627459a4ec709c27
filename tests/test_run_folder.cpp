// Run folders: a run never writes into an earlier run's folder unless asked, --overwrite removes only
// what its manifest lists, and a folder that another process writes is refused.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <functional>

#include "io/manifest.hpp"
#include "io/output_file.hpp"
#include "io/run_folder.hpp"

namespace fs = std::filesystem;

namespace {
struct InTempDir : ::testing::Test {
  fs::path old, dir;
  void SetUp() override {
    old = fs::current_path();
    dir = fs::temp_directory_path() / ("gs_runfolder_" + std::to_string(::getpid()) +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::current_path(dir);
  }
  void TearDown() override {
    fs::current_path(old);
    fs::remove_all(dir);
  }
};
void touch(const fs::path& p) { std::ofstream(p) << "x"; }

// A folder as a finished run leaves it: its files, each listed in its manifest as it was written.
void finished_run(const fs::path& p) {
  gs::io::RunFolder run = gs::io::create_run_folder(p, "db", false);
  gs::io::replace_file(p / "case.toml", "[case]\n");
  gs::io::OutputFile(p / "diagnostics.csv", gs::io::OutputFile::Mode::Truncate).write("time [s]\n");
  fs::create_directories(p / "analysis");
  touch(p / "analysis" / "summary.toml");
  gs::io::note_written_folder(p / "analysis");
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_F(InTempDir, DefaultFolderIsNumberedWhenTaken) {
  EXPECT_EQ(gs::io::create_run_folder({}, "db", false).dir, fs::path("runs/db"));
  EXPECT_EQ(gs::io::create_run_folder({}, "db", false).dir, fs::path("runs/db-2"));
}

TEST_F(InTempDir, ExistingOutFolderIsRefusedWithoutOverwrite) {
  finished_run("mine");
  EXPECT_NE(refusal([] { gs::io::create_run_folder("mine", "db", false); }).find("add --overwrite"),
            std::string::npos);
  EXPECT_TRUE(fs::exists("mine/case.toml"));
}

TEST_F(InTempDir, FilesWrittenInARunFolderAreListedInItsManifest) {
  finished_run("mine");
  const auto listed = gs::io::manifest_entries("mine");
  for (const char* name : {"manifest.txt", "run.lock", "case.toml", "case.toml.tmp", "diagnostics.csv", "analysis/"})
    EXPECT_TRUE(listed.contains(name)) << name;
  EXPECT_TRUE(gs::io::unlisted_entries("mine").empty());
}

TEST_F(InTempDir, OverwriteRemovesWhatTheManifestLists) {
  finished_run("mine");
  EXPECT_EQ(gs::io::create_run_folder("mine", "db", true).dir, fs::path("mine"));
  EXPECT_FALSE(fs::exists("mine/case.toml"));
  EXPECT_FALSE(fs::exists("mine/analysis"));
  EXPECT_EQ(gs::io::manifest_entries("mine"), (std::set<std::string>{"manifest.txt", "run.lock"}));
}

TEST_F(InTempDir, OverwriteRefusesAFolderHoldingFilesItsRunDidNotWrite) {
  finished_run("mine");
  touch("mine/notes.txt");
  fs::create_directories("mine/data");
  const std::string e = refusal([] { gs::io::create_run_folder("mine", "db", true); });
  EXPECT_NE(e.find("data/, notes.txt"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists("mine/notes.txt"));
  EXPECT_TRUE(fs::exists("mine/data"));
  EXPECT_TRUE(fs::exists("mine/case.toml")) << "nothing is removed when the overwrite is refused";
}

TEST_F(InTempDir, OverwriteRefusesAFolderWithoutManifest) {
  fs::create_directories("precious");
  touch("precious/thesis.tex");
  touch("precious/case.toml");
  EXPECT_NE(refusal([] { gs::io::create_run_folder("precious", "db", true); }).find("holds no manifest.txt"),
            std::string::npos);
  EXPECT_TRUE(fs::exists("precious/thesis.tex"));
  EXPECT_FALSE(fs::exists("precious/run.lock")) << "a refused folder gets no lock file";
}

TEST_F(InTempDir, CaseNameCannotLeaveTheRunsFolder) {
  EXPECT_THROW(gs::io::create_run_folder({}, "../../etc", false), std::invalid_argument);
  EXPECT_THROW(gs::io::create_run_folder({}, "/tmp", false), std::invalid_argument);
  EXPECT_THROW(gs::io::create_run_folder({}, "..", false), std::invalid_argument);
}

TEST_F(InTempDir, AFolderThatIsBeingWrittenIsRefused) {
  const gs::io::RunFolder first = gs::io::create_run_folder("busy", "db", false);
  EXPECT_NE(refusal([] { gs::io::lock_run_folder("busy"); }).find("is writing busy"), std::string::npos);
  EXPECT_NE(refusal([] { gs::io::create_run_folder("busy", "db", true); }).find("is writing busy"), std::string::npos);
  EXPECT_NE(refusal([] { gs::io::create_run_folder("busy", "db", false); }).find("is writing busy"), std::string::npos);
  // Two new runs of one case: the second takes the next folder.
  EXPECT_EQ(gs::io::create_run_folder({}, "db", false).dir, fs::path("runs/db"));
}

TEST_F(InTempDir, TheLockIsReleasedWhenItsHolderIsKilled) {
  fs::create_directories("held");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const auto lock = gs::io::FolderLock::try_lock("held");
    const char c = lock ? 'y' : 'n';
    if (::write(ready[1], &c, 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  EXPECT_FALSE(gs::io::FolderLock::try_lock("held").has_value()) << "the child holds the lock";
  EXPECT_NE(gs::io::in_use_message("held").find("process " + std::to_string(child)), std::string::npos);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_TRUE(gs::io::FolderLock::try_lock("held").has_value()) << "a killed holder releases the lock";
}

TEST_F(InTempDir, AnEditedManifestNeverReachesOutsideItsFolder) {
  finished_run("mine");
  touch("precious.txt");
  std::ofstream("mine/manifest.txt", std::ios::app) << "../precious.txt\n/etc\n..\n";
  EXPECT_EQ(gs::io::create_run_folder("mine", "db", true).dir, fs::path("mine"));
  EXPECT_TRUE(fs::exists("precious.txt"));
}
