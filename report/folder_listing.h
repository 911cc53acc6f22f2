#pragma once
// The files of one kind in a folder, in a stable order, for pages that show whatever a run or
// a tool left there (videos, frames, identification plots).
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::report {

// Regular files directly in `dir` whose extension is `extension` (with the dot, ".png"),
// sorted by path; empty if `dir` is not a folder.
std::vector<std::filesystem::path> sorted_files(const std::filesystem::path& dir,
                                                const std::string& extension);

}  // namespace testbed::report
