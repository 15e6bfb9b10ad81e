#pragma once
/// Errors of the io module. Their message is complete: "FILE: JSON.PATH: what is wrong".
#include <stdexcept>
#include <string>

namespace tau4d {

/// Bad input (exit code 2): a missing, unreadable or malformed file, or a field that is wrong.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& path, const std::string& what)
      : std::runtime_error(file + ": " + (path.empty() ? std::string() : path + ": ") + what),
        file_(file),
        path_(path) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string file_, path_;
};

/// An output that could not be written (exit code 2: the destination is bad).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A non-finite number reached an output (exit code 1: a bug, caught before the write).
class NonFiniteError : public std::runtime_error {
 public:
  explicit NonFiniteError(const std::string& where)
      : std::runtime_error("non-finite value in " + where + " (nothing was written)") {}
};

}  // namespace tau4d
