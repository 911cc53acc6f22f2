#pragma once
// Files the console serves: the page's own (console/static, installed with the binary), the
// chart library (Debian's libjs-dygraphs), run folders and the scenarios' images. A URL path
// becomes a file only inside its root: no "..", no absolute part, no symlink out of it.
#include <filesystem>
#include <optional>
#include <string>

namespace testbed::console {

// The page's folder: $TESTBED_CONSOLE_STATIC, <exe>/../share/testbed/console (installed), or
// the source tree's console/static (a build tree). Empty when none has index.html.
std::filesystem::path find_static_dir();
// dygraph.min.js / dygraph.min.css: next to the page, else the Debian package's folder.
std::optional<std::filesystem::path> find_dygraphs_file(const std::filesystem::path& static_dir,
                                                        const std::string& name);

// `relative` (a URL path below root) as a regular file inside root, or nullopt.
std::optional<std::filesystem::path> resolve_inside(const std::filesystem::path& root,
                                                    const std::string& relative);

// Content type by extension (the few we serve; others are octet-stream).
std::string content_type(const std::filesystem::path& file);

// The whole file, or nullopt (bounded: larger than max_bytes is refused).
std::optional<std::string> read_file(const std::filesystem::path& file,
                                     std::size_t max_bytes = 256u << 20);

}  // namespace testbed::console
