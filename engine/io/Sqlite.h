// Thin RAII wrappers over the SQLite C API, shared by the tools that read or
// write run files, and the one cell encoding every results digest uses.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace tapsim {

class Sha256;

// One open database; throwSqliteError naming the path if it cannot be opened.
class Database {
public:
    enum class Mode { ReadOnly, ReadWrite, Create };
    Database(const std::string& path, Mode mode);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    // Runs SQL without results; throwSqliteError naming the path on failure.
    void exec(const std::string& sql);
    sqlite3* get() { return db_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    sqlite3* db_ = nullptr;
};

// One prepared statement, finalized on scope exit. `where` (a file name)
// heads its error messages.
class Statement {
public:
    Statement(Database& db, const std::string& sql) : Statement(db.get(), sql, db.path()) {}
    Statement(sqlite3* db, const std::string& sql, const std::string& where);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    void bind(int k, std::int64_t v);
    void bind(int k, int v) { bind(k, std::int64_t{v}); }
    void bind(int k, double v);
    void bind(int k, const std::string& v);
    void bind(int k, const std::optional<double>& v);
    void bindBlob(int k, const std::string& v);
    // Binds the values to ?1, ?2, ... in order, steps once and resets.
    template <typename... Values>
    void insert(const Values&... values) {
        int k = 0;
        (bind(++k, values), ...);
        step();
        reset();
    }
    // True while it yields rows; throwSqliteError on an SQLite error.
    bool step();
    void reset();
    int columns() const;
    std::int64_t integer(int column) const;
    double number(int column) const;
    std::string text(int column) const;  // also blobs; "" for NULL
    sqlite3_stmt* get() { return s_; }

private:
    sqlite3* db_;
    std::string where_;
    sqlite3_stmt* s_ = nullptr;
};

// Throws the failure `rc` of an SQLite call on `db` (or of opening it, db
// null), naming the file `where`. Causes outside the input are told as such:
// a full disk, an I/O error or no memory as std::runtime_error (exit status
// 1); the file locked by another process, or not writable, as InputError
// saying so. Only the rest (not SQLite, damaged, not the expected tables)
// adds "(is it a tapsim run file?)".
[[noreturn]] void throwSqliteError(sqlite3* db, int rc, const std::string& where);

// Feeds every remaining row of `rows` into `h`, cell by cell: the SQLite type
// code as one byte, then 8 little-endian bytes (integer or IEEE-754 double)
// or, for text and blobs, an 8-byte little-endian length and the bytes.
void hashRows(Sha256& h, sqlite3_stmt* rows);

}  // namespace tapsim
