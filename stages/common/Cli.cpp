#include "Cli.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <unistd.h>

#include "Errors.h"

namespace tapsim {

CommandLine::CommandLine(int argc, char** argv, const std::string& help,
                         const std::vector<std::string>& flags) {
    auto isFlag = [&](const std::string& n) {
        for (const auto& f : flags)
            if (f == n) return true;
        return false;
    };
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::cout << help;
            std::exit(0);
        }
        if (a.rfind("--", 0) != 0 || a.size() == 2) {
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2), value;
        auto eq = name.find('=');
        if (eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        } else if (isFlag(name)) {
            value = "1";
        } else {
            if (i + 1 >= argc) throw InputError("option --" + name + " needs a value (see --help)");
            value = argv[++i];
        }
        if (options_.count(name)) throw InputError("option --" + name + " given twice");
        options_[name] = value;
        used_[name] = false;
    }
}

bool CommandLine::flag(const std::string& name) {
    auto it = options_.find(name);
    if (it == options_.end()) return false;
    used_[name] = true;
    if (it->second != "1") throw InputError("option --" + name + " takes no value");
    return true;
}

std::optional<std::string> CommandLine::option(const std::string& name) {
    auto it = options_.find(name);
    if (it == options_.end()) return std::nullopt;
    used_[name] = true;
    return it->second;
}

std::string CommandLine::option(const std::string& name, const std::string& fallback) {
    auto v = option(name);
    return v ? *v : fallback;
}

std::string CommandLine::required(const std::string& name) {
    auto v = option(name);
    if (!v) throw InputError("option --" + name + " is required (see --help)");
    return *v;
}

double CommandLine::number(const std::string& name, double lo, double hi, double fallback) {
    auto v = option(name);
    return v ? parseNumber(*v, "option --" + name, lo, hi) : fallback;
}

std::int64_t CommandLine::integer(const std::string& name, std::int64_t lo, std::int64_t hi,
                                  std::int64_t fallback) {
    auto v = option(name);
    return v ? parseInteger(*v, "option --" + name, lo, hi) : fallback;
}

void CommandLine::finish() const {
    for (const auto& [name, used] : used_)
        if (!used) throw InputError("unknown option --" + name + " (see --help)");
}

namespace {
std::string shortest(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

// strtod and strtoll skip leading white space and accept a sign; a number
// on a command line starts with a digit, a sign or a point.
bool startsLikeNumber(const std::string& text) {
    return !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' ||
                             text[0] == '+' || text[0] == '.');
}
}  // namespace

double parseNumber(const std::string& text, const std::string& what, double lo, double hi) {
    char* end = nullptr;
    errno = 0;
    const double x = startsLikeNumber(text) ? std::strtod(text.c_str(), &end) : 0.0;
    if (!startsLikeNumber(text) || *end != '\0' || errno != 0 || !std::isfinite(x) || x < lo || x > hi)
        throw InputError(what + ": expected a number in [" + shortest(lo) + ", " + shortest(hi) + "], got \"" +
                         text + "\"");
    return x;
}

std::int64_t parseInteger(const std::string& text, const std::string& what, std::int64_t lo, std::int64_t hi) {
    char* end = nullptr;
    errno = 0;
    const long long x = startsLikeNumber(text) ? std::strtoll(text.c_str(), &end, 10) : 0;
    if (!startsLikeNumber(text) || *end != '\0' || errno != 0 || x < lo || x > hi)
        throw InputError(what + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "], got \"" + text + "\"");
    return x;
}

int runMain(const char* program, const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return 1;
    }
}

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

double processCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace tapsim
