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
.stills {{ display: flex; gap: 4px; overflow-x: auto; }}
.stills img {{ height: 150px; max-width: none; }}
.missing {{ color: #888; }}
pre {{ white-space: pre-wrap; overflow-wrap: anywhere; }}
p {{ overflow-wrap: anywhere; }}
.outcome {{ font-size: 1.2em; padding: 0.4em 0.6em; border-radius: 4px; }}
.outcome.ok {{ background: #e6f4e6; }}
.outcome.bad {{ background: #fbe6e6; }}
tr.pass td:last-child {{ color: #1a7f1a; font-weight: bold; }}
tr.fail td:last-child {{ color: #b00; font-weight: bold; }}
.pair {{ display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }}
.pair figure {{ flex: 1 1 480px; }}
details > summary {{ cursor: pointer; font-size: 1.2em; margin: 1em 0 0.5em; }}
</style>
</head>
<body>
<h1>{0}</h1>
{1}<p id="load-check" hidden></p>
<script>
// Says in the page whether every image and video it names loaded (read by
// tools/check-report-in-browser.sh through headless Chromium; hidden for readers).
window.addEventListener("load", () => {{
  const media = [...document.images, ...document.querySelectorAll("video")];
  const waits = media.map((m) => m.tagName === "VIDEO"
      ? new Promise((done) => {{
          if (m.readyState >= 1) return done(true);
          m.addEventListener("loadedmetadata", () => done(true));
          m.addEventListener("error", () => done(false));
          setTimeout(() => done(m.readyState >= 1), 4000);
        }})
      : Promise.resolve(m.complete && m.naturalWidth > 0));
  Promise.all(waits).then((ok) => {{
    const bad = media.filter((m, i) => !ok[i]).map((m) => m.currentSrc || m.src);
    const out = document.getElementById("load-check");
    out.textContent = bad.length ? "failed " + bad.join(" ") : "ok " + media.length;
    out.setAttribute("data-result", bad.length ? "failed" : "ok");
    out.setAttribute("data-width", document.documentElement.scrollWidth);
  }});
}});
</script>
</body>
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
