#pragma once

// Helpers for the io tests: a scratch folder removed afterwards, whole-file reads, and Debian's
// Python for checks that need a real parser (XML, JSON) without adding a C++ dependency.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>

namespace tdem::test {

class TempDir {
public:
    explicit TempDir(const std::string& name)
        : m_path(std::filesystem::temp_directory_path() /
                 ("tdem-io-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const noexcept { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// Debian's interpreter: its standard library is always there (the `python3` first on PATH may
/// be another one).
inline bool havePython() {
    return std::filesystem::exists("/usr/bin/python3");
}

/// Runs `script` with /usr/bin/python3 on `argument`; returns its stdout, or nullopt if it
/// failed (non-zero exit, e.g. a parse error or a failed assert).
inline std::optional<std::string> runPython(const std::filesystem::path& scratch,
                                            const std::string& script,
                                            const std::filesystem::path& argument) {
    const std::filesystem::path script_file = scratch / "check.py";
    writeText(script_file, script);
    const std::string command =
        "/usr/bin/python3 '" + script_file.string() + "' '" + argument.string() + "'";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return std::nullopt;
    }
    std::string output;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) {
        output.append(buffer, n);
    }
    if (::pclose(pipe) != 0) {
        return std::nullopt;
    }
    return output;
}

} // namespace tdem::test
