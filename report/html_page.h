#pragma once
// The static HTML shell shared by the run report and the comparison: inline CSS, no
// scripts or external assets, so a folder copied anywhere still renders.
#include <filesystem>
#include <string>

namespace testbed::report {

// A full document; `title` is escaped here, `body` must already be HTML.
std::string html_document(const std::string& title, const std::string& body);

// Writes `text` to `file` in binary mode; throws std::runtime_error naming the file on failure.
void write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace testbed::report
