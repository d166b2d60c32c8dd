// Reading the rows of one SQLite table, read only, by the column names a
// command line gives (collect --table, fit --in FILE.db --table), and the
// queries of the libraries that read run and analysis files (forEachRow).
// Names are quoted as SQL identifiers, and a name that is no column of the
// table is an error ("no such column"), never a text.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace tapsim {

// One value as SQLite holds it. `number` is SQLite's reading of it as a
// double, `text` its reading as text ("" for NULL; a blob's bytes).
struct Cell {
    enum class Type { Integer, Real, Text, Blob, Null };
    Type type = Type::Null;
    double number = 0;
    std::string text;
    bool isNumber() const { return type == Type::Integer || type == Type::Real; }
};

// Why a read failed; what() is SQLite's message. Open: the file is no
// SQLite file that can be opened; Prepare: the query cannot run on it (no
// such table or column); Step: a row cannot be read (a damaged file).
class TableReadError : public std::runtime_error {
public:
    enum class Stage { Open, Prepare, Step };
    TableReadError(Stage stage, const std::string& message) : std::runtime_error(message), stage_(stage) {}
    Stage stage() const { return stage_; }

private:
    Stage stage_;
};

// "<path>: <SQLite's message> (<hint>)", for a row that cannot be read
// "<path>: <message> while reading it (<hint>)": a failed read of a run
// file, with what may be missing (`hint`).
std::string readFailure(const std::string& path, const TableReadError& e, const std::string& hint);

// A value bound to a query's parameter.
using Parameter = std::variant<double, std::string>;

// Runs the query `sql` on the file at `path` with `parameters` bound to ?1,
// ?2, ... and hands each row to `row`; TableReadError on a failure.
void forEachRow(const std::string& path, const std::string& sql, const std::vector<Parameter>& parameters,
                const std::function<void(const std::vector<Cell>&)>& row);

// Keeps the rows whose `column` holds the text `word`, or, without one, a
// number in [lo, hi] (each widened by 1e-9: a tap or cut-off written as a
// decimal still matches).
struct RowFilter {
    std::string column;
    std::optional<std::string> word;
    double lo = 0, hi = 0;
};

// `columns` of `table`, in that order; with `filter`, only the rows it
// keeps; with `orderBy` (a column), in its order, else in the table's.
struct TableSelection {
    std::string table;
    std::vector<std::string> columns;
    std::optional<RowFilter> filter;
    std::optional<std::string> orderBy;
};

void forEachSelectedRow(const std::string& path, const TableSelection& selection,
                        const std::function<void(const std::vector<Cell>&)>& row);

}  // namespace tapsim
