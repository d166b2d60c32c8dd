#include "Cli.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

#include "Errors.h"
#include "RunTables.h"

namespace tapsim {

namespace {
// A flag is given or not: "--flag=0" would read as not given, so that
// `analyse RUN --digest=0` analysed the run instead. Refused, in `app` and
// its subcommands.
void refuseFlagValues(CLI::App& app) {
    for (CLI::Option* o : app.get_options([](CLI::Option* o) { return o->get_expected_max() == 0; }))
        o->disable_flag_override();
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuseFlagValues(*sub);
}
}  // namespace

void parseOptions(CLI::App& app, int argc, char** argv) {
    refuseFlagValues(app);
    // CLI11 reads "--opt=" as "--opt" and takes the next word for its value.
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() > 3 && arg.rfind("--", 0) == 0 && arg.find('=') == arg.size() - 1)
            throw InputError("option " + arg.substr(0, arg.size() - 1) + ": expected a value after \"" + arg +
                             "\", got none (see --help)");
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();  // of the subcommand given, if any
        std::exit(0);
    } catch (const CLI::ParseError& e) {
        // An argument that fits nowhere is named first: a misspelt option
        // also leaves the option it meant missing.
        const auto extras = app.remaining(true);
        if (extras.empty()) throw InputError(std::string(e.what()) + " (see --help)");
        const std::string& extra = extras.front();
        throw InputError((extra.rfind('-', 0) == 0 ? "unknown option " + extra : "unexpected argument \"" + extra + "\"") +
                         " (see --help)");
    }
}

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    return a == b || std::filesystem::equivalent(a, b, ec);
}

void checkDistinctFiles(const std::vector<std::string>& files, const std::string& what) {
    for (std::size_t i = 0; i < files.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (sameFile(files[i], files[j]))
                throw InputError(what + ": " + files[j] + " and " + files[i] + " are one file; give each once");
}

void checkGiven(const std::string& option, const std::string& value, const std::string& what) {
    if (value.empty()) throw InputError("option " + option + ": expected " + what + ", got \"\"");
}

void checkOutput(const std::string& option, const std::string& path, const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::error_code ec;
    checkGiven(option, path, "the path of a file to write");
    const fs::path out(path);
    if (fs::is_directory(out, ec))
        throw InputError("option " + option + ": " + path + " is a folder; give the path of the file to write");
    const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    if (!fs::is_directory(folder, ec))
        throw InputError("option " + option + ": the folder " + folder.string() + " of " + path +
                         " does not exist; create it first");
    if (!fs::exists(out, ec)) return;
    if (!fs::is_regular_file(out, ec))
        throw InputError("option " + option + ": " + path + " is not a regular file (a FIFO, a device or a link to "
                         "one), which writing would replace; give the path of a file");
    for (const auto& in : inputs)
        if (!in.empty() && sameFile(in, path))
            throw InputError("option " + option + ": " + path + " is also an input (" + in +
                             "); writing it would destroy it: give another file");
    if (isRunFile(path))
        throw InputError("option " + option + ": " + path + " is a run file, whose simulation writing it would "
                         "destroy; give another file");
}

CLI::Option* addParsed(CLI::App& app, const std::string& name, const std::function<void(const std::string&)>& read,
                       const std::string& description) {
    return app.add_option_function<std::string>(name, read, description);
}

CLI::Option* addNumber(CLI::App& app, const std::string& name, double& value, double lo, double hi,
                       const std::string& description) {
    const auto read = [&value, name, lo, hi](const std::string& text) {
        value = parseNumber(text, "option " + name, lo, hi);
    };
    return addParsed(app, name, read, description)->type_name("X");
}

namespace {
std::string shortest(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

// strtod and strtoll skip leading white space and accept a sign, and strtod
// hexadecimal ("0x10", "0x1p4"), "nan" and "inf": a number on a command line
// is decimal, starting with a digit, a sign or a point.
bool startsLikeNumber(const std::string& text) {
    return !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' ||
                             text[0] == '+' || text[0] == '.') &&
           text.find_first_not_of("0123456789+-.eE") == std::string::npos;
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
        const int status = body();
        // (what a stage prints is its answer: one lost on a full disk is a failure)
        if (!std::cout.flush() || std::fflush(stdout) != 0 || std::ferror(stdout))
            throw std::runtime_error("cannot write standard output (a full disk, a file size limit?)");
        return status;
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
