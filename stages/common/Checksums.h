// The format of an archive's SHA256SUMS (data/archive/README.md), read by
// plan (an entry is read only if it is listed with its SHA-256) and by
// `archive check`: one definition of what a line is.
#pragma once

#include <functional>
#include <map>
#include <string>

namespace tapsim {

// The SHA-256 of each file SHA256SUMS `text` lists, by path. A line must be
// "<64 hex digits><two spaces><path>" (sha256sum's text mode, as `make
// archive` writes it), its path without leading or trailing blanks; a line
// that is not, or a path listed a second time, is not taken: it is passed to
// `problem` (its line number, what is wrong with it), which may throw.
std::map<std::string, std::string> parseChecksums(const std::string& text,
                                                  const std::function<void(int, const std::string&)>& problem);

}  // namespace tapsim
