#include "Checksums.h"

#include <sstream>

namespace tapsim {

std::map<std::string, std::string> parseChecksums(const std::string& text,
                                                  const std::function<void(int, const std::string&)>& problem) {
    std::map<std::string, std::string> listed;
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        const char* blanks = " \t\r";
        // (a blank around the path would name another file than the archive's)
        const bool shaped = line.size() > 66 && line.find_first_not_of("0123456789abcdef") == 64 &&
                            line.compare(64, 2, "  ") == 0 && line.find_first_of(blanks, 66) != 66 &&
                            line.find_last_of(blanks) != line.size() - 1;
        if (!shaped) {
            problem(n, "expected \"<64 hex digits>  <path>\" (two spaces between), got \"" + line + "\"");
            continue;
        }
        const std::string file = line.substr(66);
        if (!listed.emplace(file, line.substr(0, 64)).second) problem(n, "lists " + file + " twice");
    }
    return listed;
}

}  // namespace tapsim
