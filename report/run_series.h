#pragma once
// Quantities derived from log.csv columns for plotting. Each returns nullopt when a column it
// needs is absent, because logs gain and lose columns as the testbed grows.
#include <optional>
#include <vector>

#include "report/csv_table.h"

namespace testbed::report {

// |tip - tip_ref| in mm, from tip_{x,y,z}_m and tip_ref_{x,y,z}_m.
std::optional<std::vector<double>> tip_error_mm(const CsvTable& log);
// The same in the paper plane only (x and y), where the drawing is judged; the 3-D error
// includes the pen pressing into the paper along z.
std::optional<std::vector<double>> tip_plane_error_mm(const CsvTable& log);
// A column scaled by `factor` (e.g. metres to millimetres).
std::optional<std::vector<double>> scaled_column(const CsvTable& table, const char* column,
                                                 double factor);

}  // namespace testbed::report
