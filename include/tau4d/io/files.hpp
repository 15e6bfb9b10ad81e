#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace tau4d {

/// Reads a whole file; throws InputError naming it when it is missing, unreadable or larger than
/// `max_bytes` (checked before reading).
std::string read_text_file(const std::string& path, std::size_t max_bytes = std::size_t{1} << 31);

/// A file written to a temporary beside its path and renamed into place by commit(), so that the
/// path is either untouched or complete. The temporary is removed when the writer is destroyed
/// without a commit, and by remove_pending_temporaries() (called from a signal handler).
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::string& path);  ///< creates missing parent folders
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();
  void write(std::string_view text);
  /// Flushes, syncs and renames into place. Throws OutputError.
  void commit();
  [[nodiscard]] const std::string& temporary() const { return tmp_; }

 private:
  std::string path_, tmp_;
  int fd_ = -1;
  int slot_ = -1;
  bool committed_ = false;
};

/// Writes `content` atomically (AtomicFileWriter). Throws OutputError.
void write_file_atomic(const std::string& path, const std::string& content);

/// Writes a file and its companion (a model and its training log) so that they always belong
/// together: both are written to temporaries, then the old companion is removed, the main file
/// renamed into place, then the companion. A kill at any point leaves the old pair, the new
/// main file alone, or the new pair, never a new file beside an old companion.
void write_pair_atomic(const std::string& path, const std::string& content,
                       const std::string& companion_path, const std::string& companion_content);

/// Appends `text` to `path` (created when missing) and syncs it: a results file grows by whole
/// blocks. Throws OutputError.
void append_to_file(const std::string& path, const std::string& text);

/// An exclusive advisory lock (flock) on a lock file, held for the object's lifetime; it ends
/// with the process however that ends. A default-constructed lock holds nothing.
class FileLock {
 public:
  FileLock() = default;
  explicit FileLock(const std::string& path);  ///< tries once, never waits
  FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FileLock& operator=(FileLock&&) = delete;
  FileLock(const FileLock&) = delete;
  ~FileLock();
  [[nodiscard]] bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

/// Unlinks every temporary of an uncommitted AtomicFileWriter. Async-signal-safe.
void remove_pending_temporaries() noexcept;

/// Installs SIGINT, SIGTERM and SIGHUP handlers that remove pending temporaries, then end the
/// process with the signal's default action.
void install_temporary_cleanup();

}  // namespace tau4d
