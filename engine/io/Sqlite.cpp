#include "Sqlite.h"

#include <bit>
#include <filesystem>
#include <stdexcept>

#include <sqlite3.h>

#include "Errors.h"
#include "Sha256.h"

namespace tapsim {

void throwSqliteError(sqlite3* db, int rc, const std::string& where) {
    const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    switch (rc & 0xff) {
        case SQLITE_FULL:
            throw std::runtime_error(where + ": the disk is full (" + msg + "); free space and run again: " +
                                     "the step that failed wrote nothing");
        case SQLITE_IOERR:
            throw std::runtime_error(where + ": " + msg + " (a full disk, a file size limit or a failing device); " +
                                     "the step that failed wrote nothing");
        case SQLITE_NOMEM: throw std::runtime_error(where + ": out of memory (" + msg + ")");
        case SQLITE_BUSY:
        case SQLITE_LOCKED:
            throw InputError(where + ": another process holds this file (" + msg +
                             "); wait until it has finished, then run again");
        case SQLITE_READONLY:
        case SQLITE_PERM:
        case SQLITE_CANTOPEN:
            throw InputError(where + ": cannot open or write (" + msg + "); check the path and its permissions");
        case SQLITE_CONSTRAINT: throw std::runtime_error(where + ": " + msg);
        default: throw InputError(where + ": " + msg + " (is it a tapsim run file?)");
    }
}

Database::Database(const std::string& path, Mode mode) : path_(path) {
    const int flags = mode == Mode::ReadOnly    ? SQLITE_OPEN_READONLY
                      : mode == Mode::ReadWrite ? SQLITE_OPEN_READWRITE
                                                : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    if (std::error_code ec; mode != Mode::Create && std::filesystem::exists(path, ec) &&
                            !std::filesystem::is_regular_file(path, ec))
        throw InputError(path + ": is not a regular file (a FIFO or a device): a SQLite database file is expected");
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        sqlite3_close(db_);
        throwSqliteError(nullptr, rc, path);
    }
    sqlite3_busy_timeout(db_, 10000);
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const std::string& sql) {
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) throwSqliteError(db_, rc, path_);
}

Statement::Statement(sqlite3* db, const std::string& sql, const std::string& where) : db_(db), where_(where) {
    const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr);
    if (rc != SQLITE_OK) throwSqliteError(db, rc, where);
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
    throwSqliteError(db_, rc, where_);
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
        if (rc != SQLITE_ROW) throwSqliteError(sqlite3_db_handle(rows), rc, sqlite3_db_filename(sqlite3_db_handle(rows), "main"));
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
