// Errors that a user can act on.
//
// InputError: the input (a scene, a run file, a command line, a TSV) is not
// what was expected. Its message names the file, the key or option, what was
// expected and what was found. Stages turn it into exit status 2 and leave
// every output file as it was.
#pragma once

#include <stdexcept>
#include <string>

namespace tapsim {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tapsim
