#pragma once
#include <string>

namespace tau4d {

/// Reads a whole file; throws InputError naming it when it is missing or unreadable.
std::string read_text_file(const std::string& path);

/// Writes `content` to a temporary file beside `path`, then renames it into place, so that `path`
/// is either untouched or complete. Creates missing parent directories. Throws OutputError.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace tau4d
