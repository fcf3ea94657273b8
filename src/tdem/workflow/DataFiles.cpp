#include "tdem/workflow/DataFiles.hpp"

#include <system_error>

namespace tdem {

namespace fs = std::filesystem;

fs::path dataFile(std::string_view installed, std::string_view in_source) {
    std::error_code error;
    const fs::path executable = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        const fs::path copy = executable.parent_path() / TDEM_DATA_FROM_BIN / installed;
        if (fs::exists(copy)) {
            return copy.lexically_normal();
        }
    }
    const fs::path source = fs::path(TDEM_SOURCE_DIR) / in_source;
    return fs::exists(source) ? source : fs::path();
}

} // namespace tdem
