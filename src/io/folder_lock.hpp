#pragma once
// The lock of a run folder: an exclusive flock on its file run.lock, held while a run or a resume
// writes the folder, so that no second gravelsph writes it at the same time. The system releases it
// when the process ends, however it ends (a kill included); the file stays, holding the process id of
// its last holder for the message that refuses a second writer.
#include <filesystem>
#include <optional>
#include <string>

namespace gs::io {

inline constexpr const char* lock_name = "run.lock";

class FolderLock {
 public:
  // Takes the lock of dir without waiting: nullopt when another process holds it. Throws
  // std::runtime_error when the lock file cannot be created.
  static std::optional<FolderLock> try_lock(const std::filesystem::path& dir);
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// "another gravelsph (process N) is writing DIR": the refusal of a second writer, naming the holder.
std::string in_use_message(const std::filesystem::path& dir);

}  // namespace gs::io
