#pragma once
/// Whole-file input (plain or gzip, read transparently through zlib) and atomic output.
#include <string>

namespace jamdem {

/// The file's content, decompressed if it is gzip. Throws FileError naming the file.
std::string read_maybe_gzipped(const std::string& path);

/// Writes `content` to path.tmp, then renames it over `path`, so that a reader (or a run killed
/// mid-write) never sees a partial file. Throws FileError naming the file on failure.
void write_atomically(const std::string& path, const std::string& content);

}  // namespace jamdem
