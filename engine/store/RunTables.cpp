#include "RunTables.h"

#include <cstdio>
#include <exception>

#include "Errors.h"
#include "Sqlite.h"

namespace tapsim {

bool isRunFile(const std::string& path) {
    char header[16] = {};
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    const auto got = std::fread(header, 1, sizeof header, f);
    std::fclose(f);
    if (got != sizeof header || std::string(header, sizeof header) != std::string("SQLite format 3", 16)) return false;
    try {
        Database db(path, Database::Mode::ReadOnly);
        Statement s(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name IN ('run', 'state')");
        return s.step() && s.integer(0) == 2;
    } catch (const std::exception&) {
        return false;
    }
}

RunTimings readRunTimings(const std::string& path) {
    Database db(path, Database::Mode::ReadOnly);
    Statement bad(db, "SELECT tap, cpu_seconds FROM timings WHERE NOT (typeof(cpu_seconds) IN ('real', "
                      "'integer') AND cpu_seconds BETWEEN 0 AND 1e12) LIMIT 1");
    if (bad.step())
        throw InputError(path + ": timings.cpu_seconds of tap " + bad.text(0) + " is \"" + bad.text(1) +
                         "\", expected a number of seconds in [0, 1e12]: the file is damaged");
    Statement s(db, "SELECT total(cpu_seconds), max(tap) FROM timings");
    s.step();
    return {s.number(0), static_cast<int>(s.integer(1))};
}

}  // namespace tapsim
