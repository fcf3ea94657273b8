#pragma once

// A table of numbers as CSV (plate.csv, profile.csv, probe.csv, contacts.csv): one header line,
// then rows of doubles with 17 significant digits, so a tool reading it gets the exact values.

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace tdem {

class CsvTable {
public:
    explicit CsvTable(std::vector<std::string> columns);

    const std::vector<std::string>& columns() const noexcept { return m_columns; }
    std::size_t rows() const noexcept { return m_values.size() / m_columns.size(); }
    /// The value in `row`, `column` (0-based).
    double at(std::size_t row, std::size_t column) const {
        return m_values[row * m_columns.size() + column];
    }

    /// Appends a row; throws tdem::Error unless it has one value per column.
    void addRow(std::initializer_list<double> values);
    void addRow(const std::vector<double>& values);

    /// The CSV text (header and rows, '\n' line ends).
    std::string text() const;
    /// Writes text() to `path`, atomically.
    void write(const std::filesystem::path& path) const;

private:
    void addRow(const double* values, std::size_t count);

    std::vector<std::string> m_columns;
    std::vector<double> m_values; ///< row-major
};

} // namespace tdem
