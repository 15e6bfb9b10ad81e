#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tau4d {

/// The largest input of each kind, checked before reading (a file's size, or the bytes read from
/// a pipe or device): a 10,000-UAV scenario is about 3 MB and its plan about 410 MB.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxModelBytes = std::size_t{256} << 20;
inline constexpr std::size_t kMaxPlanBytes = std::size_t{1} << 30;

/// Reads a whole file; throws InputError naming it when it is missing, unreadable or larger than
/// `max_bytes` (checked before reading).
std::string read_text_file(const std::string& path, std::size_t max_bytes = std::size_t{1} << 31);

/// A file read a few megabytes at a time, so that a large input need not be held whole. Throws
/// InputError naming it when it is missing, unreadable or larger than `max_bytes`.
class FileChunks {
 public:
  FileChunks(const std::string& path, std::size_t max_bytes);
  FileChunks(const FileChunks&) = delete;
  FileChunks& operator=(const FileChunks&) = delete;
  ~FileChunks();
  /// Appends the next bytes (up to `chunk`) to `out`; false at the end of the file.
  bool next(std::string& out, std::size_t chunk = std::size_t{8} << 20);
  /// A regular file: its size is known before reading, and it can be read again.
  [[nodiscard]] bool regular() const { return regular_; }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  std::string path_;
  std::size_t max_bytes_, read_ = 0, size_ = 0;
  int fd_ = -1;
  bool regular_ = false;
};

/// A file written to a temporary beside its path and renamed into place by commit(), so that the
/// path is either untouched or complete. The temporary is removed when the writer is destroyed
/// without a commit, and by remove_pending_temporaries() (called from a signal handler).
/// What is at the path is never harmed: a symlink is written through (its target replaced), a
/// character device or a FIFO is written into directly, anything else that is not a regular file
/// is refused (OutputError). The temporary is created with O_EXCL under a random name (mkostemp).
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
  std::string path_, target_, tmp_;
  int fd_ = -1;
  int slot_ = -1;
  bool direct_ = false;  ///< a device or FIFO, written in place
  bool committed_ = false;
};

/// Files written together or not at all (a multi-file export): each is staged as a temporary
/// when added; commit() renames them all into place; destroyed uncommitted, it leaves none.
class FileSet {
 public:
  void add(const std::string& path, std::string_view content);
  void commit();

 private:
  std::vector<std::unique_ptr<AtomicFileWriter>> writers_;
};

/// Writes `content` atomically (AtomicFileWriter). Throws OutputError.
void write_file_atomic(const std::string& path, const std::string& content);

/// Writes a file and its companion (a model and its training log) so that they always belong
/// together: both are written to temporaries, then the old companion is removed, the main file
/// renamed into place, then the companion, with SIGINT, SIGTERM and SIGHUP held back over those
/// three steps. Such a signal leaves the old pair or the new pair; an uncatchable kill inside the
/// steps may leave the old or the new main file alone, never a new file beside an old companion.
void write_pair_atomic(const std::string& path, const std::string& content,
                       const std::string& companion_path, const std::string& companion_content);

/// Appends `text` to `path` (created when missing) and syncs it: a results file grows by whole
/// blocks. Throws OutputError.
void append_to_file(const std::string& path, const std::string& text);

/// An exclusive advisory lock (flock) on a lock file, held for the object's lifetime; the lock
/// ends with the process however that ends. The file is created when taken and removed when
/// released (and by the signal cleanup). A default-constructed lock holds nothing.
class FileLock {
 public:
  FileLock() = default;
  explicit FileLock(const std::string& path);  ///< tries once, never waits
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&&) = delete;
  FileLock(const FileLock&) = delete;
  ~FileLock();
  [[nodiscard]] bool held() const { return fd_ >= 0; }

 private:
  std::string path_;
  int fd_ = -1;
  int slot_ = -1;
};

/// Unlinks every temporary of an uncommitted AtomicFileWriter and every held FileLock's file.
/// Async-signal-safe.
void remove_pending_temporaries() noexcept;

/// Installs SIGINT, SIGTERM and SIGHUP handlers that remove pending temporaries, then end the
/// process with the signal's default action.
void install_temporary_cleanup();

}  // namespace tau4d
