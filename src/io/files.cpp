#include "tau4d/io/files.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "tau4d/io/errors.hpp"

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

FileChunks::FileChunks(const std::string& path, std::size_t max_bytes)
    : path_(path), max_bytes_(max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory, not a file");
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) {
    regular_ = true;
    size_ = static_cast<std::size_t>(st.st_size);
  }
  if (size_ > max_bytes) {
    ::close(fd_);
    throw InputError(path, "", "is larger than " + std::to_string(max_bytes) + " bytes");
  }
}

FileChunks::~FileChunks() {
  if (fd_ >= 0) ::close(fd_);
}

bool FileChunks::next(std::string& out, std::size_t chunk) {
  std::array<char, 1 << 16> buf{};
  std::size_t got = 0;
  while (got < chunk) {
    const ssize_t n = ::read(fd_, buf.data(), std::min(buf.size(), chunk - got));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path_, "", "read failed");
    if (n == 0) return got > 0;
    read_ += static_cast<std::size_t>(n);
    if (read_ > max_bytes_)
      throw InputError(path_, "", "is larger than " + std::to_string(max_bytes_) + " bytes");
    out.append(buf.data(), static_cast<std::size_t>(n));
    got += static_cast<std::size_t>(n);
  }
  return true;
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  FileChunks chunks(path, max_bytes);
  std::string text;
  // Room for a JSON parser's padding (simdjson reads up to 64 bytes past the end).
  if (chunks.regular()) text.reserve(chunks.size() + 64);
  while (chunks.next(text)) {
  }
  return text;
}

namespace {

/// The path a write to `path` lands on: a symlink at `path` is followed (written through, never
/// replaced), relative links from their own folder. Throws OutputError on a loop.
std::string written_path(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p.string();
    std::error_code ec;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) throw OutputError(path + ": cannot read the symlink: " + ec.message());
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  throw OutputError(path + ": too many levels of symlinks");
}

/// Opens a fresh temporary beside `target` with O_EXCL (mkostemp): a name planted in advance, a
/// symlink included, is never opened. Returns the descriptor and fills `tmp`.
int open_temporary(const std::string& target, std::string& tmp) {
  std::string name = target + ".tmp.XXXXXX";
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd >= 0) tmp = name;
  return fd;
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  target_ = written_path(path);
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw OutputError(path + ": is a directory");
  if (exists && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    // A device or a pipe is written into as it is (as a shell's > would), never replaced.
    direct_ = true;
    fd_ = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
    return;
  }
  if (exists && !S_ISREG(st.st_mode))
    throw OutputError(path + ": is not a regular file, a character device or a FIFO; not written");
  std::error_code ec;
  const fs::path folder = fs::path(target_).parent_path();
  if (!folder.empty()) fs::create_directories(folder, ec);
  fd_ = open_temporary(target_, tmp_);
  if (fd_ < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  ::fchmod(fd_, exists ? (st.st_mode & 07777) : 0644);
  slot_ = claim_slot(tmp_);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  if (!direct_) ::unlink(tmp_.c_str());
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
  if (!direct_ && std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    throw OutputError(path_ + ": cannot rename into place: " + std::strerror(errno));
  }
  committed_ = true;
  release_slot(slot_);
}

void FileSet::add(const std::string& path, std::string_view content) {
  writers_.push_back(std::make_unique<AtomicFileWriter>(path));
  writers_.back()->write(content);
}

void FileSet::commit() {
  for (auto& w : writers_) w->commit();
  writers_.clear();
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
  // The three steps run with SIGINT, SIGTERM and SIGHUP held back, so such a signal ends the
  // process after them (new pair), never between them (old main file alone).
  sigset_t held, before;
  sigemptyset(&held);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, sig);
  pthread_sigmask(SIG_BLOCK, &held, &before);
  const char* widen = std::getenv("TAU4D_TEST_PAIR_WINDOW_MS");  // tests widen the window
  std::string failure;
  if (::unlink(companion_path.c_str()) != 0 && errno != ENOENT)
    failure = companion_path + ": cannot replace: " + std::strerror(errno);
  if (widen != nullptr) ::usleep(static_cast<useconds_t>(1000 * std::atoi(widen)));
  try {
    if (failure.empty()) main_file.commit();
    if (failure.empty()) companion.commit();
  } catch (const OutputError& e) {
    failure = e.what();
  }
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  if (!failure.empty()) throw OutputError(failure);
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

FileLock::FileLock(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) return;
  // Held only if the locked file is still the one at the path (a holder that released it unlinks
  // it, and a waiter may have opened the unlinked one).
  struct stat held {
  }, named{};
  const bool locked = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  if (!locked || ::fstat(fd_, &held) != 0 || ::stat(path.c_str(), &named) != 0 ||
      held.st_ino != named.st_ino || held.st_dev != named.st_dev) {
    ::close(fd_);
    fd_ = -1;
    return;
  }
  slot_ = claim_slot(path);  // a signal's cleanup removes it too
}

FileLock::FileLock(FileLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_), slot_(other.slot_) {
  other.fd_ = -1;
  other.slot_ = -1;
}

FileLock::~FileLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: no other process holds this file
  ::close(fd_);
  release_slot(slot_);
}

}  // namespace tau4d
