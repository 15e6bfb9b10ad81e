#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "tau4d/io/errors.hpp"
#include "tau4d/io/files.hpp"

namespace tau4d {

namespace {

/// Paths of the temporaries not yet committed, readable from a signal handler: fixed storage, a
/// slot is claimed with an atomic flag before its path is written.
constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
std::array<std::atomic<int>, kSlots> slot_state{};  // 0 free, 1 claimed, 2 holds a path
std::array<std::array<char, kPathMax>, kSlots> slot_path{};

int claim_slot(const std::string& tmp) {
  if (tmp.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (slot_state[i].compare_exchange_strong(expected, 1)) {
      std::memcpy(slot_path[i].data(), tmp.c_str(), tmp.size() + 1);
      slot_state[i].store(2);
      return i;
    }
  }
  return -1;
}

void release_slot(int i) {
  if (i >= 0) slot_state[i].store(0);
}

void on_signal(int sig) {
  remove_pending_temporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void remove_pending_temporaries() noexcept {
  for (int i = 0; i < kSlots; ++i) {
    if (slot_state[i].load() == 2) ::unlink(slot_path[i].data());
  }
}

void install_temporary_cleanup() {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory, not a file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::size_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw InputError(path, "", "is larger than " + std::to_string(max_bytes) + " bytes");
  }
  std::string text;
  std::array<char, 1 << 16> buf{};
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      throw InputError(path, "", "read failed");
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      throw InputError(path, "", "is larger than " + std::to_string(max_bytes) + " bytes");
    }
    text.append(buf.data(), static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

AtomicFileWriter::AtomicFileWriter(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (fs::is_directory(target, ec)) throw OutputError(path + ": is a directory");
  tmp_ = path + ".tmp." + std::to_string(::getpid());
  slot_ = claim_slot(tmp_);
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const std::string reason = std::strerror(errno);
    release_slot(slot_);
    throw OutputError(path + ": cannot write: " + reason);
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(tmp_.c_str());
  release_slot(slot_);
}

void AtomicFileWriter::write(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(path_ + ": write failed: " + std::strerror(errno));
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFileWriter::commit() {
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw OutputError(path_ + ": write failed: " + std::strerror(errno));
  }
  fd_ = -1;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    throw OutputError(path_ + ": cannot rename into place: " + std::strerror(errno));
  }
  committed_ = true;
  release_slot(slot_);
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFileWriter out(path);
  out.write(content);
  out.commit();
}

void write_pair_atomic(const std::string& path, const std::string& content,
                       const std::string& companion_path, const std::string& companion_content) {
  AtomicFileWriter main_file(path);
  AtomicFileWriter companion(companion_path);
  main_file.write(content);
  companion.write(companion_content);
  if (::unlink(companion_path.c_str()) != 0 && errno != ENOENT) {
    throw OutputError(companion_path + ": cannot replace: " + std::strerror(errno));
  }
  main_file.commit();
  companion.commit();
}

void append_to_file(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  std::string_view rest = text;
  while (!rest.empty()) {
    const ssize_t n = ::write(fd, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw OutputError(path + ": write failed: " + std::strerror(errno));
    }
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  ::fsync(fd);
  ::close(fd);
}

FileLock::FileLock(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace tau4d
