#include "AtomicFile.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "Errors.h"

namespace tapsim {

namespace {
// "<path>.<pid>.tmp": two processes writing one path at once (two makes in
// one tree) each write their own and rename it; the last rename wins, whole.
std::string temporaryOf(const std::string& path) { return path + "." + std::to_string(getpid()) + ".tmp"; }

void writeTemporary(const std::string& tmp, const std::string& content) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                    std::fflush(f) == 0 && fsync(fileno(f)) == 0;
    if (std::fclose(f) != 0 || !ok) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    }
}
}  // namespace

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
    std::size_t written = 0;
    auto removeTemporaries = [&](std::size_t from) {
        for (std::size_t k = from; k < written; ++k) std::remove(temporaryOf(files[k].first).c_str());
    };
    try {
        for (const auto& [path, content] : files) {
            writeTemporary(temporaryOf(path), content);
            ++written;
        }
    } catch (...) {
        removeTemporaries(0);
        throw;
    }
    for (std::size_t k = 0; k < files.size(); ++k) {
        const std::string tmp = temporaryOf(files[k].first);
        if (std::rename(tmp.c_str(), files[k].first.c_str()) != 0) {
            const std::string why = std::strerror(errno);
            removeTemporaries(k);
            throw std::runtime_error("cannot rename " + tmp + " to " + files[k].first + ": " + why);
        }
    }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
    writeFilesAtomically({{path, content}});
}

void writeThroughTemporary(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
    const std::string tmp = path + ".tmp";
    std::remove(tmp.c_str());
    try {
        write(tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
    } catch (...) {
        std::remove(tmp.c_str());
        std::remove((tmp + "-journal").c_str());
        throw;
    }
}

std::string readWholeFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a file");
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
        throw InputError(path + ": is not a regular file (a FIFO or a device, which may never end); give a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    std::string text;
    std::vector<char> buffer(1 << 16);
    while (text.size() < maxBytes) {
        in.read(buffer.data(), static_cast<std::streamsize>(std::min(buffer.size(), maxBytes - text.size())));
        if (in.gcount() == 0) break;
        text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
    return text;
}

}  // namespace tapsim
