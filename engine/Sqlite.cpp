#include "Sqlite.h"

#include <bit>
#include <stdexcept>

#include <sqlite3.h>

#include "Errors.h"
#include "Sha256.h"

namespace tapsim {

Database::Database(const std::string& path, Mode mode) : path_(path) {
    const int flags = mode == Mode::ReadOnly    ? SQLITE_OPEN_READONLY
                      : mode == Mode::ReadWrite ? SQLITE_OPEN_READWRITE
                                                : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        throw InputError(path + ": cannot open as SQLite: " + msg);
    }
    sqlite3_busy_timeout(db_, 10000);
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        const std::string msg = err ? err : "unknown error";
        sqlite3_free(err);
        throw InputError(path_ + ": " + msg);
    }
}

Statement::Statement(sqlite3* db, const std::string& sql, const std::string& where) : db_(db), where_(where) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
        throw InputError(where + ": " + sqlite3_errmsg(db) + " (is it a tapsim run file?)");
}

Statement::~Statement() { sqlite3_finalize(s_); }

void Statement::bind(int k, std::int64_t v) { sqlite3_bind_int64(s_, k, v); }
void Statement::bind(int k, double v) { sqlite3_bind_double(s_, k, v); }
void Statement::bind(int k, const std::string& v) {
    sqlite3_bind_text(s_, k, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}
void Statement::bind(int k, const std::optional<double>& v) {
    if (v) bind(k, *v);
    else sqlite3_bind_null(s_, k);
}
void Statement::bindBlob(int k, const std::string& v) {
    sqlite3_bind_blob(s_, k, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}

bool Statement::step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(where_ + ": sqlite: " + sqlite3_errmsg(db_));
}

void Statement::reset() { sqlite3_reset(s_); }

int Statement::columns() const { return sqlite3_column_count(s_); }

std::int64_t Statement::integer(int column) const { return sqlite3_column_int64(s_, column); }

double Statement::number(int column) const { return sqlite3_column_double(s_, column); }

std::string Statement::text(int column) const {
    const auto* p = sqlite3_column_blob(s_, column);
    return p ? std::string(static_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(s_, column)))
             : std::string();
}

namespace {
void appendLittleEndian(std::string& out, std::uint64_t bits) {
    for (int k = 0; k < 8; ++k) out += static_cast<char>((bits >> (8 * k)) & 0xff);
}
}  // namespace

void hashRows(Sha256& h, sqlite3_stmt* rows) {
    const int columns = sqlite3_column_count(rows);
    for (;;) {
        const int rc = sqlite3_step(rows);
        if (rc == SQLITE_DONE) return;
        if (rc != SQLITE_ROW) throw std::runtime_error(std::string("sqlite: ") + sqlite3_errstr(rc));
        for (int c = 0; c < columns; ++c) {
            const int type = sqlite3_column_type(rows, c);
            std::string cell(1, static_cast<char>(type));
            if (type == SQLITE_INTEGER) {
                appendLittleEndian(cell, static_cast<std::uint64_t>(sqlite3_column_int64(rows, c)));
            } else if (type == SQLITE_FLOAT) {
                appendLittleEndian(cell, std::bit_cast<std::uint64_t>(sqlite3_column_double(rows, c)));
            } else if (type != SQLITE_NULL) {
                const auto* p = static_cast<const char*>(sqlite3_column_blob(rows, c));
                const auto n = static_cast<std::size_t>(sqlite3_column_bytes(rows, c));
                appendLittleEndian(cell, n);
                cell.append(p ? p : "", n);
            }
            h.update(cell);
        }
    }
}

}  // namespace tapsim
