// Write-then-rename: a file either holds its complete new content or is left
// as it was. The content goes to "<path>.tmp" in the same folder, is flushed,
// and is renamed over <path> (rename(2) is atomic within one file system).
#pragma once

#include <string>

namespace tapsim {

void writeFileAtomically(const std::string& path, const std::string& content);

// The whole content of a file; InputError naming the path if it cannot be read.
std::string readWholeFile(const std::string& path);

}  // namespace tapsim
