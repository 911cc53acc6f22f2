#include "report/html_figure.h"

#include <fmt/format.h>

#include <algorithm>

#include "report/text_escape.h"

namespace testbed::report {

namespace fs = std::filesystem;

fs::path shown_file(const std::vector<fs::path>& files) {
  const auto png = std::find_if(files.begin(), files.end(),
                                [](const fs::path& f) { return f.extension() == ".png"; });
  return png != files.end() ? *png : files.front();
}

std::string video_figure(const fs::path& file) {
  const std::string src = html_escape(url_path(file.filename()));
  return fmt::format(
      "<figure><video controls preload=\"metadata\" src=\"{0}\"></video><figcaption>"
      "<a href=\"{0}\">{1}</a></figcaption></figure>\n",
      src, html_escape(file.filename().string()));
}

std::string html_figure(const std::vector<fs::path>& files, const std::string& caption,
                        const fs::path& dir_from_page) {
  if (files.empty()) return {};
  auto href = [&](const fs::path& f) {
    return html_escape(url_path(dir_from_page / f.filename()));
  };
  std::string links;
  for (const fs::path& f : files) {
    links += fmt::format(" <a href=\"{}\">{}</a>", href(f),
                         html_escape(f.extension().string().substr(1)));
  }
  return fmt::format(
      "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{} |{}</figcaption>"
      "</figure>\n",
      href(shown_file(files)), html_escape(caption), html_escape(caption), links);
}

std::optional<fs::path> path_from_page(const fs::path& target, const fs::path& page_dir) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return std::nullopt;
  const fs::path rel = fs::relative(fs::absolute(target, ec), fs::absolute(page_dir, ec), ec);
  if (ec || rel.empty()) return std::nullopt;
  return rel;
}

}  // namespace testbed::report
