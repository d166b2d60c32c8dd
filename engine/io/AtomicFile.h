// Write-then-rename: a file either holds its complete new content or is left
// as it was. The content goes to "<path>.<process id>.tmp" in the same folder
// (its own for each process: two writing one path at once never clash), is
// flushed, and is renamed over <path> (rename(2) is atomic within one file
// system).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tapsim {

void writeFileAtomically(const std::string& path, const std::string& content);

// Several files that belong together (path, content): every content is
// written to its temporary first, and only when all are written are they
// renamed, in order. A failure to write any of them (a missing folder, a full
// disk) leaves every path as it was.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

// For a writer that needs a path of its own (SQLite): write(tmp) with tmp =
// "<path>.tmp", then tmp renamed over path. tmp is removed if either fails,
// so that path holds its whole new content or is left as it was.
void writeThroughTemporary(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// The whole content of a file, or its first maxBytes; InputError naming the
// path if it cannot be read.
std::string readWholeFile(const std::string& path, std::size_t maxBytes = std::string::npos);

}  // namespace tapsim
