#include "tdem/io/Csv.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/Numbers.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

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

std::optional<std::size_t> CsvTable::column(std::string_view name) const noexcept {
    const auto it = std::find(m_columns.begin(), m_columns.end(), name);
    return it == m_columns.end() ? std::nullopt
                                 : std::optional<std::size_t>(it - m_columns.begin());
}

namespace {

std::vector<std::string_view> splitCommas(std::string_view line) {
    std::vector<std::string_view> fields;
    while (true) {
        const std::size_t comma = line.find(',');
        fields.push_back(trimBlanks(line.substr(0, comma)));
        if (comma == std::string_view::npos) {
            return fields;
        }
        line.remove_prefix(comma + 1);
    }
}

} // namespace

CsvTable parseCsvTable(std::string_view text, const std::string& source_name) {
    std::optional<CsvTable> table;
    std::vector<double> row;
    int number = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view line = trimBlanks(text.substr(0, end));
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        ++number;
        if (line.empty()) {
            continue;
        }
        const std::vector<std::string_view> fields = splitCommas(line);
        if (!table) {
            table.emplace(std::vector<std::string>(fields.begin(), fields.end()));
            continue;
        }
        if (fields.size() != table->columns().size()) {
            throw Error(ErrorContext{source_name, number, ""},
                        fmt::format("expected {} fields ({}), got {}", table->columns().size(),
                                    fmt::join(table->columns(), ","), fields.size()));
        }
        row.clear();
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const std::optional<double> value = parseDouble(fields[c]);
            if (!value) {
                throw Error(
                    ErrorContext{source_name, number, table->columns()[c]},
                    fmt::format("column {}: expected a number, got '{}'", c + 1, fields[c]));
            }
            row.push_back(*value);
        }
        table->addRow(row);
    }
    if (!table) {
        throw Error(ErrorContext{source_name, 0, ""}, "empty CSV table: no header line");
    }
    return std::move(*table);
}

CsvTable readCsvTable(const std::filesystem::path& path) {
    std::error_code ignored;
    std::ifstream in(path, std::ios::binary);
    if (!in || std::filesystem::is_directory(path, ignored)) {
        throw Error(ErrorContext{path.string(), 0, ""}, "cannot read the CSV table");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseCsvTable(text.view(), path.string());
}

} // namespace tdem
