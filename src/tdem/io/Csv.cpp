#include "tdem/io/Csv.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"

#include <fmt/format.h>

namespace tdem {

CsvTable::CsvTable(std::vector<std::string> columns) : m_columns(std::move(columns)) {
    if (m_columns.empty()) {
        throw Error("a CSV table needs at least one column");
    }
    for (const std::string& name : m_columns) {
        if (name.empty() || name.find_first_of(",\"\n\r") != std::string::npos) {
            throw Error(fmt::format("CSV column name '{}' is empty or holds a comma, quote or line "
                                    "break",
                                    name));
        }
    }
}

void CsvTable::addRow(const double* values, std::size_t count) {
    if (count != m_columns.size()) {
        throw Error(fmt::format("a CSV row of {} values for {} columns ({})", count,
                                m_columns.size(), fmt::join(m_columns, ",")));
    }
    m_values.insert(m_values.end(), values, values + count);
}

void CsvTable::addRow(std::initializer_list<double> values) {
    addRow(values.begin(), values.size());
}

void CsvTable::addRow(const std::vector<double>& values) {
    addRow(values.data(), values.size());
}

std::string CsvTable::text() const {
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out), "{}\n", fmt::join(m_columns, ","));
    const std::size_t n = m_columns.size();
    for (std::size_t k = 0; k < m_values.size(); ++k) {
        fmt::format_to(std::back_inserter(out), "{:.17g}{}", m_values[k],
                       (k + 1) % n == 0 ? '\n' : ',');
    }
    return fmt::to_string(out);
}

void CsvTable::write(const std::filesystem::path& path) const {
    writeFileAtomic(path, text());
}

} // namespace tdem
