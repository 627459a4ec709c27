#include "io/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <string>
#include <utility>

#include "io/manifest.hpp"
#include "io/output_file.hpp"

namespace gs::io {

namespace fs = std::filesystem;

std::optional<FolderLock> FolderLock::try_lock(const fs::path& dir) {
  const fs::path file = dir / lock_name;
  note_written(file);
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) fail(file, "creating the run folder's lock", errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) return std::nullopt;
    fail(file, "locking the run folder", error);
  }
  // The holder's process id, for the message of a second writer. On a full disk it may not fit: the
  // lock holds all the same, and the message names no process.
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool named = ::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) > 0;
  (void)named;
  return FolderLock(fd);
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

std::string in_use_message(const fs::path& dir) {
  std::ifstream in(dir / lock_name);
  std::string pid;
  in >> pid;
  const std::string who = pid.empty() ? "another gravelsph" : fmt::format("another gravelsph (process {})", pid);
  return fmt::format("{} is writing {}: a run folder takes one run at a time; wait for it to end, or stop it", who,
                     dir.string());
}

}  // namespace gs::io
