// The case-file reader (io/CaseFile.hpp), toml++'s parser included. An accepted case must also
// keep toToml's promise: the resolved case, printed, reads back as itself.
#include "Fuzzing.hpp"
#include "tdem/io/CaseFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    tdem::CaseConfig config;
    try {
        config = tdem::parseCaseString(tdem::fuzz::asText(data, size), "fuzz.toml");
    } catch (const tdem::Error&) {
        return 0;
    }
    const std::string resolved = tdem::toToml(config);
    try {
        if (tdem::toToml(tdem::parseCaseString(resolved, "fuzz.toml")) != resolved) {
            tdem::fuzz::finding("the resolved case reads back as another case:\n" + resolved);
        }
    } catch (const tdem::Error& e) {
        tdem::fuzz::finding(std::string("the resolved case does not read back: ") + e.what() +
                            "\n" + resolved);
    }
    return 0;
}
