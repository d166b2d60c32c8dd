#include "DataInput.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "AtomicFile.h"
#include "Errors.h"
#include "TableReader.h"

namespace tapsim {

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream s(line);
    while (std::getline(s, cell, '\t')) cells.push_back(cell);
    if (!line.empty() && line.back() == '\t') cells.emplace_back();
    return cells;
}

// The start of a cell's text for a message (a cell may be very long).
std::string quoted(const std::string& text) {
    return "\"" + (text.size() > 40 ? text.substr(0, 40) + "...\" (" + std::to_string(text.size()) + " characters)"
                                     : text + "\"");
}

// A number as a message shows it (up to 6 significant digits).
std::string cell(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// A finite decimal number, the whole cell: InputError naming where it was
// read otherwise (white space, hexadecimal, trailing or embedded characters).
double finiteNumber(const std::string& text, const std::string& where) {
    char* end = nullptr;
    errno = 0;
    const bool decimal = !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
    const double v = decimal ? std::strtod(text.c_str(), &end) : 0.0;
    if (!decimal || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
        throw InputError(where + ": expected a finite number, got " + quoted(text));
    return v;
}

// InputError if a run holds one x twice (duplicated rows would count twice
// in the mean over runs), or, without a run column, if two points share an x
// (they would be averaged silently, and lose their sigmas).
void checkOnePointPerRunAndX(const std::vector<DataPoint>& points, const ColumnChoice& columns,
                             const std::string& path) {
    std::set<std::pair<std::string, double>> seen;
    for (const auto& p : points) {
        if (seen.emplace(p.run, p.x).second) continue;
        if (!columns.run)
            throw InputError(path + ": " + columns.x + " = " + cell(p.x) +
                             " twice; give --run COLUMN for several runs");
        throw InputError(path + ": run " + quoted(p.run) + " holds " + columns.x + " = " + cell(p.x) +
                         " twice (each run gives one point per " + columns.x + ")");
    }
}

std::size_t columnIndex(const std::vector<std::string>& header, const std::string& name,
                        const std::string& path) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    std::string known;
    for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
    throw InputError(path + ": no column \"" + name + "\" (the header has: " + known + ")");
}

}  // namespace

std::vector<DataPoint> readTsvPoints(const std::string& path, const ColumnChoice& columns) {
    std::istringstream in(readWholeFile(path));
    std::string line;
    std::vector<std::string> header;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
            throw InputError(path + ": starts with a byte-order mark (UTF-8 BOM): save it without one");
        if (line.empty() || line[0] == '#') continue;
        header = splitTabs(line);
        break;
    }
    if (header.empty()) throw InputError(path + ": no header line (tab-separated column names)");
    for (std::size_t i = 0; i < header.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (header[i] == header[j])
                throw InputError(path + ": the header names column " + quoted(header[i]) + " twice");
    const std::size_t ix = columnIndex(header, columns.x, path), iy = columnIndex(header, columns.y, path);
    constexpr std::size_t none = std::string::npos;  // column not asked for
    const std::size_t irun = columns.run ? columnIndex(header, *columns.run, path) : none;
    const std::size_t isig = columns.sigma ? columnIndex(header, *columns.sigma, path) : none;
    std::vector<DataPoint> points;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        const auto cells = splitTabs(line);
        const std::string at = path + ": line " + std::to_string(lineNo);
        if (cells.size() != header.size())
            throw InputError(at + ": expected " + std::to_string(header.size()) + " tab-separated cells, got " +
                             std::to_string(cells.size()));
        DataPoint p;
        p.x = finiteNumber(cells[ix], at + ", column " + columns.x);
        p.y = finiteNumber(cells[iy], at + ", column " + columns.y);
        if (irun != none) p.run = cells[irun];
        if (isig != none) {
            p.sigma = finiteNumber(cells[isig], at + ", column " + *columns.sigma);
            if (!(*p.sigma > 0.0)) throw InputError(at + ", column " + *columns.sigma + ": sigma must be > 0");
        }
        points.push_back(p);
    }
    if (points.empty()) throw InputError(path + ": no data rows after the header");
    checkOnePointPerRunAndX(points, columns, path);
    return points;
}

std::vector<DataPoint> readSqlitePoints(const std::string& path, const std::string& table,
                                        const ColumnChoice& columns) {
    TableSelection selection{table, {columns.x, columns.y}, std::nullopt, std::nullopt};
    if (columns.run) selection.columns.push_back(*columns.run);
    if (columns.sigma) selection.columns.push_back(*columns.sigma);
    std::vector<DataPoint> points;
    int row = 0;
    const auto number = [&](const Cell& c, const std::string& name) {
        const std::string at = path + ": table " + table + ", row " + std::to_string(row) + ", column " + name;
        if (!c.isNumber())
            throw InputError(at + ": expected a number, got " + (c.type == Cell::Type::Null ? "NULL" : "text"));
        if (!std::isfinite(c.number)) throw InputError(at + ": expected a finite number");
        return c.number;
    };
    const auto point = [&](const std::vector<Cell>& cells) {
        ++row;
        DataPoint p;
        p.x = number(cells[0], columns.x);
        p.y = number(cells[1], columns.y);
        std::size_t next = 2;
        if (columns.run) p.run = cells[next++].text;
        if (columns.sigma) {
            p.sigma = number(cells[next], *columns.sigma);
            if (!(*p.sigma > 0.0))
                throw InputError(path + ": table " + table + ", row " + std::to_string(row) + ", column " +
                                 *columns.sigma + ": sigma must be > 0");
        }
        points.push_back(p);
    };
    try {
        forEachSelectedRow(path, selection, point);
    } catch (const TableReadError& e) {
        switch (e.stage()) {
            case TableReadError::Stage::Open: throw InputError(path + ": cannot open as SQLite: " + e.what());
            case TableReadError::Stage::Prepare:
                throw InputError(path + ": table " + table + ": " + e.what() + " (check --table and the column options)");
            case TableReadError::Stage::Step: throw InputError(path + ": table " + table + ": " + e.what());
        }
    }
    if (points.empty()) throw InputError(path + ": table " + table + " has no rows");
    checkOnePointPerRunAndX(points, columns, path);
    return points;
}

}  // namespace tapsim
