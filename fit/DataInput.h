// Reading the points of a fit from a TSV file or from a table of an SQLite
// file (fit/README.md gives both formats).
//
// TSV: a header line naming the columns (tab-separated), then one row per
// point; lines starting with '#' are comments. SQLite: any table; columns
// are read as numbers (the run column as text). Every value must be a finite
// number: a NaN, an empty cell or text throws InputError naming the file,
// the line (or row) and the column. Each x comes once per run (once, without
// a run column).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Laws.h"

namespace tapsim {

struct ColumnChoice {
    std::string x, y;
    std::optional<std::string> run, sigma;
};

std::vector<DataPoint> readTsvPoints(const std::string& path, const ColumnChoice& columns);
std::vector<DataPoint> readSqlitePoints(const std::string& path, const std::string& table,
                                        const ColumnChoice& columns);

}  // namespace tapsim
