#pragma once
// One line of a CSV file as its cells: the reading side of the files outputs/ writes, for the
// code that reads a run's files back (report/'s tables and gallery, the virtual sensor's force
// profile from a log.csv). Commas separate cells; a cell in double quotes may hold commas, and
// "" inside quotes is one quote (RFC 4180). Cells are not trimmed: "a, b" is "a" and " b".
#include <string>
#include <vector>

namespace testbed::outputs {

// At least one cell: an empty line is one empty cell, "a," is "a" and "".
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace testbed::outputs
