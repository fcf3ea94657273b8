#include "tdem/io/AtomicFile.hpp"

#include "tdem/core/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <string>
#include <unistd.h>

namespace tdem {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
    throw Error(ErrorContext{path.string(), 0, ""},
                "cannot write the file: " + what + ": " + std::strerror(error));
}

/// Removes the temporary file unless dismissed: any early exit cleans up after itself.
class TemporaryFile {
public:
    explicit TemporaryFile(std::filesystem::path path) : m_path(std::move(path)) {}
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        if (m_fd >= 0) {
            ::close(m_fd);
        }
        if (m_armed) {
            ::unlink(m_path.c_str());
        }
    }
    int& fd() noexcept { return m_fd; }
    void arm() noexcept { m_armed = true; }
    void dismiss() noexcept { m_armed = false; }

private:
    std::filesystem::path m_path;
    int m_fd = -1;
    bool m_armed = false;
};

void syncFolder(const std::filesystem::path& path) {
    // Makes the rename itself durable; a folder that cannot be opened or synced (some network
    // file systems) does not make the file less complete, so failure here is not an error.
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

} // namespace

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());
    return temporary;
}

void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
    const std::filesystem::path temporary = temporaryPathFor(path);
    TemporaryFile file(temporary);
    file.fd() = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (file.fd() < 0) {
        fail(path, "cannot create " + temporary.string(), errno);
    }
    file.arm();
    while (!content.empty()) {
        const ssize_t written = ::write(file.fd(), content.data(), content.size());
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            fail(path, "write to " + temporary.string() + " failed", errno);
        }
        content.remove_prefix(static_cast<std::size_t>(written));
    }
    if (::fsync(file.fd()) != 0) {
        fail(path, "fsync of " + temporary.string() + " failed", errno);
    }
    const int fd = file.fd();
    file.fd() = -1;
    if (::close(fd) != 0) {
        fail(path, "close of " + temporary.string() + " failed", errno);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        fail(path, "rename from " + temporary.string() + " failed", errno);
    }
    file.dismiss();
    syncFolder(path);
}

void writeFileAtomic(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& write) {
    // The text is built in memory first: the largest files (VTK frames, checkpoints of 1e5
    // spheres) are tens of MB, and a write that throws half-way then never touches the disk.
    std::ostringstream out;
    write(out);
    if (!out) {
        throw Error(ErrorContext{path.string(), 0, ""}, "cannot write the file: formatting failed");
    }
    writeFileAtomic(path, out.view());
}

} // namespace tdem
