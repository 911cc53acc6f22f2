#pragma once
// A file that a reader always finds whole, even when the disk fills up while it is being
// replaced (metrics.json: a run that ends on a full disk must still say how it ended).
//
// At the start the file is written with a first text padded with spaces to `reserve_bytes` (JSON
// and YAML allow trailing white space), while there is room. replace() then writes the final
// text beside it and renames it into place, so a reader sees either the old or the new file,
// whole. Where the disk has no room for that copy, the final text is written over the reserved
// bytes in place (they are the file's own: no new space), padded to the same size; a text that
// does not fit there is replaced by the shorter `fallback`.
#include <cstddef>
#include <filesystem>
#include <string>

namespace testbed::outputs {

// Writes `text` to `file` through a temporary beside it and a rename. Returns "" or the
// failure, naming the file and the system's error; the temporary is removed on failure.
std::string write_file_atomically(const std::filesystem::path& file, const std::string& text);

class ReservedFile {
 public:
  // Throws std::runtime_error naming the file and the error when it cannot be written.
  ReservedFile(std::filesystem::path file, const std::string& first_text,
               std::size_t reserve_bytes);
  // Returns "" when `text` replaced the file atomically; otherwise the failure, and the file
  // holds `text` (or `fallback`) in its reserved bytes when even that could be written.
  std::string replace(const std::string& text, const std::string& fallback);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::size_t reserved_bytes_;
};

}  // namespace testbed::outputs
