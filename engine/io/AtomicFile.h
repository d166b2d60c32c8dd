// Write-then-rename: a file either holds its complete new content or is left
// as it was. The content goes to "<path>.tmp" in the same folder, is flushed,
// and is renamed over <path> (rename(2) is atomic within one file system).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tapsim {

void writeFileAtomically(const std::string& path, const std::string& content);

// Several files that belong together (path, content): every content is
// written to its "<path>.tmp" first, and only when all are written are they
// renamed, in order. A failure to write any of them (a missing folder, a full
// disk) leaves every path as it was.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

// The whole content of a file; InputError naming the path if it cannot be read.
std::string readWholeFile(const std::string& path);

}  // namespace tapsim
