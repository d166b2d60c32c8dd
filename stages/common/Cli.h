// What every stage's main shares: option parsing, --help, exit statuses and
// terminal progress.
//
// Exit statuses: 0 success; 2 bad input (InputError: a file, key or option is
// wrong, the message says which and what was expected); 1 anything else.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tapsim {

class CommandLine {
public:
    // Options are "--name value" or "--name=value"; flags are "--name".
    // `flags` lists the options that take no value. --help prints `help` and exits 0.
    CommandLine(int argc, char** argv, const std::string& help,
                const std::vector<std::string>& flags = {});

    bool flag(const std::string& name);
    std::optional<std::string> option(const std::string& name);
    std::string option(const std::string& name, const std::string& fallback);
    std::string required(const std::string& name);
    double number(const std::string& name, double lo, double hi, double fallback);
    std::int64_t integer(const std::string& name, std::int64_t lo, std::int64_t hi,
                         std::int64_t fallback);
    const std::vector<std::string>& positional() const { return positional_; }
    // Rejects options no accessor asked for.
    void finish() const;

private:
    std::map<std::string, std::string> options_;
    std::map<std::string, bool> used_;
    std::vector<std::string> positional_;
};

// The whole of `text` as a number (an integer) in [lo, hi]: "10abc", " 5",
// "", "nan" and "inf" are refused. InputError "<what>: expected ..., got
// "<text>"" otherwise. Every number of a command line is read by these.
double parseNumber(const std::string& text, const std::string& what, double lo, double hi);
std::int64_t parseInteger(const std::string& text, const std::string& what, std::int64_t lo, std::int64_t hi);

// Runs body(); maps InputError to status 2 and other exceptions to status 1,
// printing "<program>: <message>" on standard error.
int runMain(const char* program, const std::function<int()>& body);

// True when standard error is a terminal (progress is shown only then).
bool stderrIsTerminal();

// CPU seconds used by this process.
double processCpuSeconds();

}  // namespace tapsim
