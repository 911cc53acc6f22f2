#include "report/html_page.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "report/text_escape.h"

namespace testbed::report {

std::string html_document(const std::string& title, const std::string& body) {
  return fmt::format(R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{0}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }}
table {{ border-collapse: collapse; margin: 0.5em 0 1.5em; }}
th, td {{ border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }}
td.num {{ text-align: right; font-variant-numeric: tabular-nums; }}
th.section {{ background: #eef; }}
figure {{ margin: 1em 0; }}
img, video {{ max-width: 100%; border: 1px solid #ddd; }}
.stills img {{ max-width: 32%; }}
.missing {{ color: #888; }}
</style>
</head>
<body>
<h1>{0}</h1>
{1}</body>
</html>
)",
                     html_escape(title), body);
}

void write_text_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
}

}  // namespace testbed::report
