#pragma once
// Pieces of HTML every report page builds the same way: a plot as a <figure> with a link per
// file format, and links from one page to files elsewhere by relative path.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace testbed::report {

// The file a page shows of one plot written in several formats: the PNG when there is one
// (browsers and Markdown viewers show it everywhere), else the first. `files` must not be empty.
std::filesystem::path shown_file(const std::vector<std::filesystem::path>& files);

// `<figure>` showing `files` (one plot, several formats) with `caption` and a link to each
// format. The files are referred to as `dir_from_page / <file name>`, so a page can show
// plots kept in a subfolder ("plots") or next to it (empty). Empty string if `files` is.
std::string html_figure(const std::vector<std::filesystem::path>& files, const std::string& caption,
                        const std::filesystem::path& dir_from_page = {});

// `<figure>` with a video player for `file` (next to the page) and a link to it.
std::string video_figure(const std::filesystem::path& file);

// `target` relative to the folder `page_dir` (both may be relative to the working folder), so
// folders moved together keep their links; nullopt if `target` does not exist or no relative
// path can be formed.
std::optional<std::filesystem::path> path_from_page(const std::filesystem::path& target,
                                                    const std::filesystem::path& page_dir);

}  // namespace testbed::report
