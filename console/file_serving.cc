#include "console/file_serving.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace testbed::console {

namespace fs = std::filesystem;

namespace {

fs::path exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

fs::path find_static_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("TESTBED_CONSOLE_STATIC")) candidates.emplace_back(env);
  const fs::path exe = exe_dir();
  if (!exe.empty()) candidates.push_back(exe.parent_path() / "share" / "testbed" / "console");
#ifdef TESTBED_CONSOLE_SOURCE_STATIC_DIR
  candidates.emplace_back(TESTBED_CONSOLE_SOURCE_STATIC_DIR);
#endif
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c / "index.html", ec)) return c;
  }
  return {};
}

std::optional<fs::path> find_dygraphs_file(const fs::path& static_dir, const std::string& name) {
  for (const fs::path& dir : {static_dir, fs::path("/usr/share/javascript/dygraphs")}) {
    std::error_code ec;
    if (!dir.empty() && fs::is_regular_file(dir / name, ec)) return dir / name;
  }
  return std::nullopt;
}

std::optional<fs::path> resolve_inside(const fs::path& root, const std::string& relative) {
  if (relative.empty() || relative.size() > 1024 || relative.front() == '/') return std::nullopt;
  const fs::path rel(relative);
  for (const fs::path& part : rel) {
    if (part == ".." || part == "." || part.empty()) return std::nullopt;
  }
  std::error_code ec;
  const fs::path root_real = fs::canonical(root, ec);
  if (ec) return std::nullopt;
  const fs::path file = fs::canonical(root_real / rel, ec);
  if (ec || !fs::is_regular_file(file, ec)) return std::nullopt;
  // A symlink inside the root may point out of it: the real path must stay inside.
  const auto [r, f] = std::mismatch(root_real.begin(), root_real.end(), file.begin(), file.end());
  if (r != root_real.end()) return std::nullopt;
  return file;
}

std::string content_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".bmp") return "image/bmp";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".mp4") return "video/mp4";
  if (ext == ".csv" || ext == ".txt" || ext == ".yaml" || ext == ".md") {
    return "text/plain; charset=utf-8";
  }
  return "application/octet-stream";
}

std::optional<std::string> read_file(const fs::path& file, std::size_t max_bytes) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > max_bytes) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace testbed::console
