// What every stage's main shares: options (CLI11, which generates --help),
// exit statuses and terminal progress.
//
// Exit statuses: 0 success (also --help); 2 bad input (InputError: a file,
// key or option is wrong, the message says which and what was expected);
// 1 anything else.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ItemList.h"  // splitList, for options that are lists

namespace tapsim {

// Parses the command line into the options of `app` (and of its
// subcommands). --help (-h) prints the help of the command or subcommand
// given and exits with status 0. A command line that does not fit (an
// unknown option, a missing value, an option given twice, a stray argument,
// a value given to a flag: --digest=0, an empty value: --scene=)
// is an InputError naming the option or argument and what was expected.
void parseOptions(CLI::App& app, int argc, char** argv);

// The whole of `text` as a decimal number (an integer) in [lo, hi]: "10abc",
// " 5", "", "nan", "inf" and hexadecimal ("0x10", "0x1p4") are refused. InputError "<what>: expected ..., got
// "<text>"" otherwise. Every number of a command line is read by these.
double parseNumber(const std::string& text, const std::string& what, double lo, double hi);
std::int64_t parseInteger(const std::string& text, const std::string& what, std::int64_t lo, std::int64_t hi);

// An option whose text `read` takes (and checks, throwing InputError) when
// the command line is parsed.
CLI::Option* addParsed(CLI::App& app, const std::string& name, const std::function<void(const std::string&)>& read,
                       const std::string& description);

// An option holding a number in [lo, hi], read by parseNumber into `value`
// (which keeps its default when the option is not given).
CLI::Option* addNumber(CLI::App& app, const std::string& name, double& value, double lo, double hi,
                       const std::string& description);

// The same for an integer, read by parseInteger.
template <typename Integer>
CLI::Option* addInteger(CLI::App& app, const std::string& name, Integer& value, std::int64_t lo, std::int64_t hi,
                        const std::string& description) {
    const auto read = [&value, name, lo, hi](const std::string& text) {
        value = static_cast<Integer>(parseInteger(text, "option " + name, lo, hi));
    };
    return addParsed(app, name, read, description)->type_name("N");
}

// The scales every scene file gives a patch for, smallest first.
inline const std::vector<std::string> kScales = {"smoke", "quick", "paper"};

// Whether two paths name one file (the same path, or one file by two paths).
bool sameFile(const std::string& a, const std::string& b);

// InputError if two of `files` (what they are: `what`) are one file: it would
// be read, or counted, twice.
void checkDistinctFiles(const std::vector<std::string>& files, const std::string& what);

// InputError unless option `option` was given a non-empty `value`; `what`
// says what was expected ("the path of a scene file").
void checkGiven(const std::string& option, const std::string& value, const std::string& what);

// Checks a file that option `option` names to be written, before anything is
// read or written: InputError unless it is not empty, its folder exists, it is
// a regular file if it exists (not a folder, FIFO or device),
// it is none of `inputs` (the same file by any path: writing it would
// destroy what is read), and it is no run file (a simulation; an archive
// entry may be replaced).
void checkOutput(const std::string& option, const std::string& path, const std::vector<std::string>& inputs);

// Runs body(); maps InputError to status 2 and other exceptions to status 1,
// printing "<program>: <message>" on standard error; status 1 too when what
// body() printed on standard output could not be written.
int runMain(const char* program, const std::function<int()>& body);

// True when standard error is a terminal (progress is shown only then).
bool stderrIsTerminal();

// CPU seconds used by this process.
double processCpuSeconds();

}  // namespace tapsim
