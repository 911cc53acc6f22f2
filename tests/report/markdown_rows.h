#pragma once
// Reading back the Markdown tables the report writes, cell by cell.
#include <sstream>
#include <string>
#include <vector>

namespace testbed::report::testing {

// The cells of every Markdown table row whose first cell is `name`, in file order (a study
// may have several rows of one name, e.g. ours and a published one).
inline std::vector<std::vector<std::string>> md_rows(const std::string& md,
                                                     const std::string& name) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(md);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| " + name + " |", 0) != 0) continue;
    std::vector<std::string> cells;
    size_t start = 2;
    for (size_t bar = line.find(" |", start); bar != std::string::npos;
         bar = line.find(" |", start)) {
      cells.push_back(line.substr(start, bar - start));
      start = bar + 3;
    }
    out.push_back(cells);
  }
  return out;
}

}  // namespace testbed::report::testing
