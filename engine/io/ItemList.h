// Comma-separated lists, as options and keys give them ("1,5,10:20").
#pragma once

#include <string>
#include <vector>

namespace tapsim {

// The items of a comma-separated list (option or key `what`): InputError for
// an empty item ("a,,b", "a,", "") or an item given twice.
std::vector<std::string> splitList(const std::string& text, const std::string& what);

}  // namespace tapsim
