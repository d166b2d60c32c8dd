#include "TableReader.h"

#include <memory>

#include <sqlite3.h>

namespace tapsim {

namespace {

// A name as an SQL identifier: "a""b" for a"b.
std::string quotedName(const std::string& name) {
    std::string q = "\"";
    for (char ch : name) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

Cell cellOf(sqlite3_stmt* s, int column) {
    Cell c;
    switch (sqlite3_column_type(s, column)) {
        case SQLITE_INTEGER: c.type = Cell::Type::Integer; break;
        case SQLITE_FLOAT: c.type = Cell::Type::Real; break;
        case SQLITE_TEXT: c.type = Cell::Type::Text; break;
        case SQLITE_BLOB: c.type = Cell::Type::Blob; break;
        default: return c;
    }
    // (the type first: reading a number as text converts it)
    c.number = sqlite3_column_double(s, column);
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(s, column));
    if (text) c.text.assign(text, static_cast<std::size_t>(sqlite3_column_bytes(s, column)));
    return c;
}

}  // namespace

std::string readFailure(const std::string& path, const TableReadError& e, const std::string& hint) {
    const bool reading = e.stage() == TableReadError::Stage::Step;  // a damaged file: not a shorter table
    return path + ": " + e.what() + (reading ? " while reading it (" : " (") + hint + ")";
}

void forEachRow(const std::string& path, const std::string& sql, const std::vector<Parameter>& parameters,
                const std::function<void(const std::vector<Cell>&)>& row) {
    sqlite3* raw = nullptr;
    if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        const std::string why = raw ? sqlite3_errmsg(raw) : "out of memory";
        sqlite3_close(raw);
        throw TableReadError(TableReadError::Stage::Open, why);
    }
    std::unique_ptr<sqlite3, decltype(&sqlite3_close)> db(raw, sqlite3_close);
    // A double-quoted name that is no column is an error, not a text.
    sqlite3_db_config(db.get(), SQLITE_DBCONFIG_DQS_DML, 0, nullptr);
    sqlite3_stmt* rawStatement = nullptr;
    if (sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &rawStatement, nullptr) != SQLITE_OK)
        throw TableReadError(TableReadError::Stage::Prepare, sqlite3_errmsg(db.get()));
    std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)> s(rawStatement, sqlite3_finalize);
    for (std::size_t k = 0; k < parameters.size(); ++k) {
        const int at = static_cast<int>(k) + 1;
        if (const auto* text = std::get_if<std::string>(&parameters[k]))
            sqlite3_bind_text(s.get(), at, text->c_str(), -1, SQLITE_TRANSIENT);
        else
            sqlite3_bind_double(s.get(), at, std::get<double>(parameters[k]));
    }
    const int columns = sqlite3_column_count(s.get());
    std::vector<Cell> cells(static_cast<std::size_t>(columns));
    int rc;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
        for (int k = 0; k < columns; ++k) cells[static_cast<std::size_t>(k)] = cellOf(s.get(), k);
        row(cells);
    }
    if (rc != SQLITE_DONE) throw TableReadError(TableReadError::Stage::Step, sqlite3_errmsg(db.get()));
}

void forEachSelectedRow(const std::string& path, const TableSelection& selection,
                        const std::function<void(const std::vector<Cell>&)>& row) {
    std::string sql = "SELECT ";
    for (std::size_t k = 0; k < selection.columns.size(); ++k) sql += (k ? ", " : "") + quotedName(selection.columns[k]);
    sql += " FROM " + quotedName(selection.table);
    std::vector<Parameter> parameters;
    if (const auto& f = selection.filter) {
        const std::string column = quotedName(f->column);
        if (f->word) {
            sql += " WHERE " + column + " = ?1";
            parameters = {*f->word};
        } else {
            sql += " WHERE " + column + " >= ?1 - 1e-9 AND " + column + " <= ?2 + 1e-9";
            parameters = {f->lo, f->hi};
        }
    }
    if (selection.orderBy) sql += " ORDER BY " + quotedName(*selection.orderBy);
    forEachRow(path, sql, parameters, row);
}

}  // namespace tapsim
