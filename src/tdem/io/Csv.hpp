#pragma once

// A table of numbers as CSV (plate.csv, profile.csv, probe.csv, contacts.csv): one header line,
// then rows of doubles with 17 significant digits, so a tool reading it gets the exact values.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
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

    /// The index of column `name`, if there is one.
    std::optional<std::size_t> column(std::string_view name) const noexcept;

private:
    void addRow(const double* values, std::size_t count);

    std::vector<std::string> m_columns;
    std::vector<double> m_values; ///< row-major
};

/// Reads a table written by CsvTable (e.g. plate.csv, to continue it on --resume): a header line,
/// then rows of numbers, one per column. Throws tdem::Error naming the file, line and column of
/// a field that is not a number or a row of the wrong length.
CsvTable readCsvTable(const std::filesystem::path& path);

/// As readCsvTable, from text; `source_name` names it in errors.
CsvTable parseCsvTable(std::string_view text, const std::string& source_name);

} // namespace tdem
