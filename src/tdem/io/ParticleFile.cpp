#include "tdem/io/ParticleFile.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/LammpsData.hpp"
#include "tdem/io/Numbers.hpp"
#include "tdem/neighbor/CellGrid.hpp"
#include "tdem/solver/HealthCheck.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace tdem {
namespace {

/// What a column of a particle file means.
enum class Field {
    Id,
    X,
    Y,
    Z,
    Radius,
    Diameter,
    Vx,
    Vy,
    Vz,
    Wx,
    Wy,
    Wz,
    Temperature,
    Material,
    Type, ///< a dump's LAMMPS atom type, read only with particles.types
    Ignored
};

struct Line {
    std::string_view text;
    int number = 0; ///< 1-based
};

std::vector<Line> splitLines(std::string_view text) {
    std::vector<Line> lines;
    int number = 1;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        lines.push_back({text.substr(0, end), number++});
        if (end == std::string_view::npos) {
            break;
        }
        text.remove_prefix(end + 1);
    }
    return lines;
}

std::vector<std::string_view> splitFields(std::string_view text, bool csv) {
    std::vector<std::string_view> fields;
    if (csv) {
        while (true) {
            const std::size_t comma = text.find(',');
            fields.push_back(trimBlanks(text.substr(0, comma)));
            if (comma == std::string_view::npos) {
                break;
            }
            text.remove_prefix(comma + 1);
        }
        return fields;
    }
    return splitBlanks(text);
}

bool isBlank(std::string_view text) {
    return trimBlanks(text).empty();
}

/// The columns of a file, mapped to fields, and the checks on the set of names.
struct Layout {
    std::vector<Field> fields;
    std::vector<std::string> names;
    bool has(Field f) const { return std::find(fields.begin(), fields.end(), f) != fields.end(); }
};

std::optional<Field> csvField(std::string_view name) {
    static const std::unordered_map<std::string_view, Field> fields{
        {"id", Field::Id},
        {"x", Field::X},
        {"y", Field::Y},
        {"z", Field::Z},
        {"radius", Field::Radius},
        {"vx", Field::Vx},
        {"vy", Field::Vy},
        {"vz", Field::Vz},
        {"wx", Field::Wx},
        {"wy", Field::Wy},
        {"wz", Field::Wz},
        {"temperature", Field::Temperature},
        {"material", Field::Material}};
    const auto it = fields.find(name);
    return it == fields.end() ? std::nullopt : std::optional(it->second);
}

std::optional<Field> dumpField(std::string_view name) {
    static const std::unordered_map<std::string_view, Field> fields{
        {"id", Field::Id},
        {"x", Field::X},
        {"y", Field::Y},
        {"z", Field::Z},
        {"xu", Field::X},
        {"yu", Field::Y},
        {"zu", Field::Z},
        {"radius", Field::Radius},
        {"diameter", Field::Diameter},
        {"vx", Field::Vx},
        {"vy", Field::Vy},
        {"vz", Field::Vz},
        {"omegax", Field::Wx},
        {"omegay", Field::Wy},
        {"omegaz", Field::Wz},
        {"wx", Field::Wx},
        {"wy", Field::Wy},
        {"wz", Field::Wz},
        {"temperature", Field::Temperature},
        {"f_Temp", Field::Temperature},
        {"f_Temp[0]", Field::Temperature},
        {"type", Field::Type}};
    const auto it = fields.find(name);
    return it == fields.end() ? std::nullopt : std::optional(it->second);
}

/// Said when a file read as CSV (the format of last resort) has no CSV header: what the other
/// formats start with, so that a file of one of them with a broken start is recognised.
constexpr const char* kNotAnotherFormat =
    ". It is not one of the other formats tdem reads either: a LAMMPS/LIGGGHTS dump (first line "
    "'ITEM: TIMESTEP'), a LAMMPS/LIGGGHTS data file (a title line, then a header line 'N atoms' "
    "and an 'Atoms' section) or Yade text (first line '#format x_y_z_r')";

/// The columns of a header; a dump's `type` is read only when `map_types` (particles.types).
Layout makeLayout(const std::vector<std::string_view>& names, ParticleFileFormat format,
                  const std::string& source, int line, ParticleFileContents& out,
                  bool map_types = false) {
    const bool csv = format == ParticleFileFormat::Csv;
    const auto fail = [&](const std::string& message) {
        throw Error(ErrorContext{source, line, ""}, message);
    };
    Layout layout;
    std::vector<std::string> unknown;
    for (const std::string_view name : names) {
        if (name.empty()) {
            fail("empty column name in the header");
        }
        if (!csv && (name == "xs" || name == "ys" || name == "zs" || name == "xsu" ||
                     name == "ysu" || name == "zsu")) {
            fail(fmt::format("scaled coordinates ('{}') are not supported: dump x y z instead",
                             name));
        }
        std::optional<Field> field = csv ? csvField(name) : dumpField(name);
        if (field == Field::Type && !map_types) {
            field.reset(); // ignored, as before particles.types existed
        }
        if (!field) {
            if (csv) {
                unknown.emplace_back(name);
            } else {
                out.ignored_columns.emplace_back(name);
            }
        }
        const Field f = field.value_or(Field::Ignored);
        if (f != Field::Ignored && layout.has(f)) {
            const auto first = std::find(layout.fields.begin(), layout.fields.end(), f);
            fail(fmt::format("columns '{}' and '{}' give the same quantity",
                             layout.names[first - layout.fields.begin()], name));
        }
        layout.fields.push_back(f);
        layout.names.emplace_back(name);
    }
    if (!unknown.empty() &&
        std::string_view("0123456789+-.").find(names[0].front()) != std::string_view::npos) {
        fail(std::string("the first line holds numbers, not column names: a CSV bed starts "
                         "with a header line such as x,y,z,radius") +
             kNotAnotherFormat);
    }
    if (!unknown.empty()) {
        const bool semicolons = names.size() == 1 && names[0].find(';') != std::string_view::npos;
        fail(fmt::format("unknown column(s) {}; a CSV bed has x, y, z, radius and optionally id, "
                         "vx, vy, vz, wx, wy, wz, temperature, material{}{}",
                         fmt::join(unknown, ", "),
                         semicolons ? " (fields are separated by commas, not semicolons)" : "",
                         kNotAnotherFormat));
    }
    for (const auto& [f, name] : {std::pair{Field::X, "x"}, {Field::Y, "y"}, {Field::Z, "z"}}) {
        if (!layout.has(f)) {
            fail(fmt::format("missing column '{}'", name));
        }
    }
    if (layout.has(Field::Radius) && layout.has(Field::Diameter)) {
        fail("columns 'radius' and 'diameter' both give the size: keep one");
    }
    if (!layout.has(Field::Radius) && !layout.has(Field::Diameter)) {
        fail(csv ? "missing column 'radius'" : "missing column 'radius' (or 'diameter')");
    }
    const auto group = [&](Field a, Field b, Field c, std::string_view what) {
        const int n = layout.has(a) + layout.has(b) + layout.has(c);
        if (n != 0 && n != 3) {
            fail(fmt::format("{} needs all three components", what));
        }
        return n == 3;
    };
    out.has_velocity = group(Field::Vx, Field::Vy, Field::Vz, "velocity (vx, vy, vz)");
    out.has_angular_velocity =
        group(Field::Wx, Field::Wy, Field::Wz,
              csv ? "angular velocity (wx, wy, wz)" : "angular velocity (omegax, omegay, omegaz)");
    out.has_temperature = layout.has(Field::Temperature);
    out.has_id = layout.has(Field::Id);
    out.has_material = layout.has(Field::Material) || layout.has(Field::Type);
    if (map_types && !layout.has(Field::Type)) {
        fail("particles.types gives the materials of the dump's atom types, but 'ITEM: ATOMS' has "
             "no 'type' column: dump it (dump custom ... id type x y z radius), or remove "
             "particles.types from the case");
    }
    return layout;
}

} // namespace

std::uint16_t materialOfType(long long type, std::span<const std::uint16_t> type_materials,
                             std::string& why) {
    const auto defined = static_cast<long long>(type_materials.size());
    if (type < 1 || type > defined) {
        why = fmt::format("atom type {} has no material: particles.types names the materials of "
                          "types 1 to {} (a LAMMPS type starts at 1); {}",
                          type, defined,
                          type < 1 ? "write the file's types from 1"
                                   : fmt::format("add the material of type {} to particles.types "
                                                 "in the case",
                                                 type));
        return 0;
    }
    return type_materials[static_cast<std::size_t>(type - 1)];
}

namespace {

/// A dump's `type` field as its material (materialOfType), or fail's error.
template <class Fail>
std::uint16_t typeMaterial(std::string_view field, std::span<const std::uint16_t> type_materials,
                           const Fail& fail) {
    const std::optional<long long> type = parseInteger(field);
    if (!type) {
        fail(fmt::format("expected an integer atom type, got '{}'", field));
    }
    std::string why;
    const std::uint16_t material = materialOfType(*type, type_materials, why);
    if (!why.empty()) {
        fail(why);
    }
    return material;
}

/// Turns rows into particles, checking every field.
class RowReader {
public:
    RowReader(const Layout& layout, const std::string& source, ParticleFileContents& out,
              std::span<const std::string> material_names,
              std::span<const std::uint16_t> type_materials = {})
        : m_layout(layout), m_source(source), m_out(out), m_material_names(material_names),
          m_type_materials(type_materials) {}

    void add(const Line& line, const std::vector<std::string_view>& fields) {
        if (fields.size() != m_layout.fields.size()) {
            throw Error(ErrorContext{m_source, line.number, ""},
                        fmt::format("expected {} fields ({}), got {}", m_layout.fields.size(),
                                    fmt::join(m_layout.names, " "), fields.size()));
        }
        double values[static_cast<int>(Field::Ignored)] = {};
        std::uint32_t id = static_cast<std::uint32_t>(m_rows++); // by row, unless given
        std::uint16_t material = 0;
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const Field f = m_layout.fields[c];
            if (f == Field::Ignored) {
                continue;
            }
            const auto fail = [&](const std::string& message) {
                throw Error(ErrorContext{m_source, line.number, m_layout.names[c]},
                            fmt::format("column {}: {}", c + 1, message));
            };
            if (f == Field::Id) {
                const std::optional<long long> value = parseInteger(fields[c]);
                if (!value || *value < 0 || *value > std::numeric_limits<std::uint32_t>::max()) {
                    fail(fmt::format("expected an integer id in [0, 4294967295], got '{}'",
                                     fields[c]));
                }
                id = static_cast<std::uint32_t>(*value);
                continue;
            }
            if (f == Field::Material) {
                material = materialOf(fields[c], fail);
                continue;
            }
            if (f == Field::Type) {
                material = typeMaterial(fields[c], m_type_materials, fail);
                continue;
            }
            const std::optional<double> value = parseDouble(fields[c]);
            if (!value) {
                fail(fields[c].empty() ? std::string("expected a number, got an empty field")
                                       : fmt::format("expected a number, got '{}'", fields[c]));
            }
            if (!std::isfinite(*value)) {
                fail(fmt::format("expected a finite number, got '{}'", fields[c]));
            }
            if ((f == Field::Radius || f == Field::Diameter) && !(*value > 0.0)) {
                fail(fmt::format("expected a {} > 0 [m], got {}",
                                 f == Field::Radius ? "radius" : "diameter", fields[c]));
            }
            // Half the smallest double is 0: such a diameter would give a sphere of radius 0.
            if (f == Field::Diameter && !(0.5 * *value > 0.0)) {
                fail(fmt::format("expected a diameter > 0 [m] with a radius > 0, got {}",
                                 fields[c]));
            }
            // 0 K is how tdem writes a temperature that was never set (before any heat stage).
            if (f == Field::Temperature && *value < 0.0) {
                fail(fmt::format("expected an absolute temperature >= 0 [K], got {}", fields[c]));
            }
            values[static_cast<int>(f)] = *value;
        }
        if (const auto [it, inserted] = m_id_lines.emplace(id, line.number); !inserted) {
            throw Error(ErrorContext{m_source, line.number, "id"},
                        fmt::format("duplicate id {} (first on line {})", id, it->second));
        }
        const auto v = [&](Field f) { return values[static_cast<int>(f)]; };
        const double radius =
            m_layout.has(Field::Radius) ? v(Field::Radius) : 0.5 * v(Field::Diameter);
        Particles& p = m_out.particles;
        const std::size_t k =
            p.add({v(Field::X), v(Field::Y), v(Field::Z)}, radius, material, v(Field::Temperature));
        p.id[k] = id;
        p.velocity[k] = {v(Field::Vx), v(Field::Vy), v(Field::Vz)};
        p.angular_velocity[k] = {v(Field::Wx), v(Field::Wy), v(Field::Wz)};
        m_lines.push_back(line.number);
    }

    /// Passes over a row another reader keeps (its id by row still counts it).
    void skip() { ++m_rows; }

    /// Checks the bed as a whole, once every row is in (checkParticleBed).
    void finish() const { checkParticleBed(m_out.particles, m_lines, m_source); }

private:
    /// A `material` field: a sphere-material index or a name of `m_material_names`.
    template <class Fail>
    std::uint16_t materialOf(std::string_view field, const Fail& fail) const {
        const std::size_t known = m_material_names.size();
        const std::string valid = known == 0
                                      ? std::string("this bed is read without a case: indices only")
                                      : fmt::format("the case's materials: {} (index 0 to {})",
                                                    fmt::join(m_material_names, ", "), known - 1);
        if (const std::optional<long long> index = parseInteger(field)) {
            const long long most = known == 0 ? 65535 : static_cast<long long>(known) - 1;
            if (*index < 0 || *index > most) {
                fail(fmt::format("material index {} is not defined; {}", *index, valid));
            }
            return static_cast<std::uint16_t>(*index);
        }
        const auto found = std::find(m_material_names.begin(), m_material_names.end(), field);
        if (found == m_material_names.end()) {
            fail(fmt::format("unknown material '{}'; {}. Define it in [materials.{}] of the case, "
                             "or write its index",
                             field, valid, field));
        }
        return static_cast<std::uint16_t>(found - m_material_names.begin());
    }

    const Layout& m_layout;
    const std::string& m_source;
    ParticleFileContents& m_out;
    std::span<const std::string> m_material_names;
    std::span<const std::uint16_t> m_type_materials;
    std::unordered_map<std::uint32_t, int> m_id_lines;
    std::vector<int> m_lines; ///< the line of each particle
    std::size_t m_rows = 0;   ///< the rows added or skipped
};

[[noreturn]] void noParticles(const std::string& source, int line) {
    throw Error(ErrorContext{source, line, ""}, "the file holds no particles");
}

/// CSV (header line, comma-separated) or Yade text (fixed columns x y z r, blank-separated).
ParticleFileContents parseColumns(const std::vector<Line>& lines, const std::string& source,
                                  ParticleFileFormat format,
                                  std::span<const std::string> material_names) {
    ParticleFileContents out;
    out.format = format;
    const bool csv = format == ParticleFileFormat::Csv;
    std::size_t k = 0;
    const auto skippable = [](std::string_view text) {
        text = trimBlanks(text);
        return text.empty() || text.front() == '#';
    };
    while (k < lines.size() && skippable(lines[k].text)) {
        ++k;
    }
    if (k == lines.size()) {
        noParticles(source, lines.empty() ? 0 : lines.back().number);
    }
    const std::vector<std::string_view> yade_columns{"x", "y", "z", "radius"};
    const Layout layout =
        csv ? makeLayout(splitFields(lines[k].text, true), format, source, lines[k].number, out)
            : makeLayout(yade_columns, ParticleFileFormat::Csv, source, lines[k].number, out);
    RowReader reader(layout, source, out, material_names);
    for (k += csv ? 1 : 0; k < lines.size(); ++k) {
        if (!skippable(lines[k].text)) {
            reader.add(lines[k], splitFields(lines[k].text, csv));
        }
    }
    if (out.particles.empty()) {
        noParticles(source, lines.back().number);
    }
    reader.finish();
    return out;
}

bool isItem(std::string_view text, std::string_view item) {
    text = trimBlanks(text);
    return text.substr(0, item.size()) == item;
}

ParticleFileContents parseDump(const std::vector<Line>& lines, const std::string& source,
                               std::span<const std::uint16_t> type_materials) {
    ParticleFileContents out;
    out.format = ParticleFileFormat::LammpsDump;
    std::size_t k = lines.size();
    while (k > 0 && trimBlanks(lines[k - 1].text) != "ITEM: TIMESTEP") {
        --k;
    }
    if (k == 0) {
        throw Error(ErrorContext{source, 1, ""},
                    "a LAMMPS dump needs an 'ITEM: TIMESTEP' line; none found");
    }
    const int snapshot_line = lines[k - 1].number;
    const auto fail = [&](int line, const std::string& message) {
        throw Error(ErrorContext{source, line, ""}, message);
    };
    const auto next = [&](std::string_view what) -> const Line& {
        if (k >= lines.size()) {
            fail(lines.back().number, fmt::format("the file ends where {} should follow; it is "
                                                  "truncated",
                                                  what));
        }
        return lines[k++];
    };
    const auto integer = [&](const Line& line, std::string_view what) {
        const std::optional<long long> value = parseInteger(line.text);
        if (!value) {
            fail(line.number,
                 fmt::format("expected {} (an integer), got '{}'", what, trimBlanks(line.text)));
        }
        return *value;
    };
    out.timestep = integer(next("the timestep"), "the timestep");
    std::optional<long long> count;
    int count_line = 0;
    while (true) {
        const Line& line = next("'ITEM: ATOMS ...'");
        if (isItem(line.text, "ITEM: NUMBER OF ATOMS")) {
            const Line& value = next("the number of atoms");
            count = integer(value, "the number of atoms");
            count_line = value.number;
            if (*count < 0 || *count > std::numeric_limits<std::uint32_t>::max()) {
                fail(value.number, fmt::format("expected a number of atoms in [0, 4294967295], "
                                               "got {}",
                                               *count));
            }
        } else if (isItem(line.text, "ITEM: BOX BOUNDS")) {
            Box box;
            for (double Vec3::*axis : {&Vec3::x, &Vec3::y, &Vec3::z}) {
                const Line& bounds = next("the box bounds");
                const auto fields = splitFields(bounds.text, false);
                std::optional<double> lo;
                std::optional<double> hi;
                if (fields.size() == 2 || fields.size() == 3) {
                    lo = parseDouble(fields[0]);
                    hi = parseDouble(fields[1]);
                }
                if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi)) {
                    fail(bounds.number, fmt::format("expected box bounds 'lo hi' (or 'lo hi "
                                                    "tilt'), got '{}'",
                                                    trimBlanks(bounds.text)));
                }
                box.lo.*axis = *lo;
                box.hi.*axis = *hi;
            }
            out.box = box;
        } else if (isItem(line.text, "ITEM: ATOMS")) {
            if (!count) {
                fail(line.number, fmt::format("'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS' in "
                                              "the snapshot of line {}",
                                              snapshot_line));
            }
            std::vector<std::string_view> names = splitFields(line.text, false);
            names.erase(names.begin(), names.begin() + 2);
            const Layout layout =
                makeLayout(names, out.format, source, line.number, out, !type_materials.empty());
            // The declared count is checked against the rows before anything is allocated for it.
            std::size_t rows = 0;
            for (std::size_t r = k; r < lines.size(); ++r) {
                rows += !isBlank(lines[r].text);
            }
            if (rows != static_cast<std::size_t>(*count)) {
                fail(count_line,
                     fmt::format("the snapshot of line {} declares {} atoms but {} rows follow "
                                 "'ITEM: ATOMS' (line {}){}",
                                 snapshot_line, *count, rows, line.number,
                                 rows < static_cast<std::size_t>(*count) ? "; the file is truncated"
                                                                         : ""));
            }
            if (*count == 0) {
                noParticles(source, count_line);
            }
            RowReader reader(layout, source, out, {}, type_materials);
            for (; k < lines.size(); ++k) {
                if (!isBlank(lines[k].text)) {
                    reader.add(lines[k], splitFields(lines[k].text, false));
                }
            }
            reader.finish();
            return out;
        } else {
            fail(line.number, fmt::format("expected 'ITEM: NUMBER OF ATOMS', 'ITEM: BOX BOUNDS' "
                                          "or 'ITEM: ATOMS', got '{}'",
                                          trimBlanks(line.text)));
        }
    }
}

void appendNumber(fmt::memory_buffer& out, double value, char separator) {
    fmt::format_to(std::back_inserter(out), "{}{:.17g}", separator, value);
}

/// `text` without a leading UTF-8 byte-order mark: spreadsheets often start a CSV with one, and it
/// is not part of the header.
std::string_view withoutByteOrderMark(std::string_view text) noexcept {
    constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";
    if (text.substr(0, byte_order_mark.size()) == byte_order_mark) {
        text.remove_prefix(byte_order_mark.size());
    }
    return text;
}

/// The format of a file whose first non-blank line is `first`. A Yade file starts with the word
/// "#format"; a CSV comment such as "#formatted by ..." does not make one.
ParticleFileFormat formatOf(std::string_view first) {
    if (isItem(first, "ITEM:")) {
        return ParticleFileFormat::LammpsDump;
    }
    const std::vector<std::string_view> words = splitFields(first, false);
    return !words.empty() && words[0] == "#format" ? ParticleFileFormat::YadeText
                                                   : ParticleFileFormat::Csv;
}

} // namespace

void checkParticleBed(const Particles& p, const std::vector<int>& lines,
                      const std::string& source) {
    if (p.empty()) {
        return;
    }
    Vec3 lo = p.position.front();
    Vec3 hi = lo;
    double max_radius = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        lo = {std::min(lo.x, p.position[i].x), std::min(lo.y, p.position[i].y),
              std::min(lo.z, p.position[i].z)};
        hi = {std::max(hi.x, p.position[i].x), std::max(hi.y, p.position[i].y),
              std::max(hi.z, p.position[i].z)};
        max_radius = std::max(max_radius, p.radius[i]);
    }
    const Vec3 extent = hi - lo;
    if (!isFinite(extent) || !std::isfinite(2.0 * max_radius)) {
        throw Error(ErrorContext{source, 0, ""},
                    fmt::format("the bed spans from ({}, {}, {}) to ({}, {}, {}) m with "
                                "radii up to {} m: more than a double can hold",
                                lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, max_radius));
    }
    const double limit = HealthLimits{}.max_relative_overlap;
    CellGrid grid;
    grid.build(p.position, 2.0 * max_radius);
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        grid.forEachCandidate(i, [&](std::uint32_t j) {
            const double smaller = std::min(p.radius[i], p.radius[j]);
            const double overlap = p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]);
            if (j > i && overlap > limit * smaller) {
                throw Error(ErrorContext{source, lines[j], ""},
                            fmt::format("particles {} (line {}) and {} overlap by {:.3g}% of "
                                        "the smaller radius; a bed may overlap by at most "
                                        "{:.3g}% (the run's health check)",
                                        p.id[i], lines[i], p.id[j], 100.0 * overlap / smaller,
                                        100.0 * limit));
            }
        });
    }
}

ParticleFileFormat detectParticleFileFormat(std::string_view text) {
    text = withoutByteOrderMark(text);
    const std::string_view whole = text;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        if (!isBlank(text.substr(0, end))) {
            const ParticleFileFormat format = formatOf(text.substr(0, end));
            return format == ParticleFileFormat::Csv && looksLikeLammpsData(whole)
                       ? ParticleFileFormat::LammpsData
                       : format;
        }
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    }
    return ParticleFileFormat::Csv;
}

ParticleFileContents parseParticleText(std::string_view text, const std::string& source_name,
                                       std::span<const std::string> material_names,
                                       std::span<const std::uint16_t> type_materials) {
    text = withoutByteOrderMark(text);
    if (detectParticleFileFormat(text) == ParticleFileFormat::LammpsData) {
        return parseLammpsData(text, source_name, type_materials);
    }
    const std::vector<Line> lines = splitLines(text);
    const auto first = std::find_if(lines.begin(), lines.end(),
                                    [](const Line& line) { return !isBlank(line.text); });
    const ParticleFileFormat format =
        first == lines.end() ? ParticleFileFormat::Csv : formatOf(first->text);
    if (format == ParticleFileFormat::LammpsDump) {
        return parseDump(lines, source_name, type_materials);
    }
    if (!type_materials.empty()) {
        throw Error(ErrorContext{source_name, 0, ""},
                    fmt::format("particles.types gives the materials of LAMMPS atom types, but "
                                "this is a {} file, which has none: give it a 'material' column{} "
                                "and remove particles.types from the case",
                                format == ParticleFileFormat::Csv ? "CSV" : "Yade text",
                                format == ParticleFileFormat::Csv ? "" : " (as a CSV file)"));
    }
    if (format == ParticleFileFormat::YadeText) {
        const std::vector<std::string_view> words = splitFields(first->text, false);
        if (words.size() != 2 || words[1] != "x_y_z_r") {
            throw Error(ErrorContext{source_name, first->number, ""},
                        fmt::format("unsupported Yade text format '{}': export with format "
                                    "x_y_z_r (#format x_y_z_r)",
                                    trimBlanks(first->text)));
        }
        return parseColumns(lines, source_name, ParticleFileFormat::YadeText, material_names);
    }
    return parseColumns(lines, source_name, ParticleFileFormat::Csv, material_names);
}

ParticleFileContents readParticleFile(const std::filesystem::path& file,
                                      std::span<const std::string> material_names,
                                      std::span<const std::uint16_t> type_materials) {
    std::error_code ignored;
    if (std::filesystem::is_directory(file, ignored)) {
        throw Error(ErrorContext{file.string(), 0, ""}, "is a folder, not a particle file");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw Error(ErrorContext{file.string(), 0, ""}, "cannot open the particle file");
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw Error(ErrorContext{file.string(), 0, ""}, "cannot read the particle file");
    }
    return parseParticleText(text.view(), file.string(), material_names, type_materials);
}

ParticleFileContents readParticleCsvRows(const std::filesystem::path& file, std::size_t part,
                                         std::size_t parts) {
    const std::string source = file.string();
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw Error(ErrorContext{source, 0, ""}, "cannot open the particle file");
    }
    ParticleFileContents out;
    std::optional<Layout> layout;
    std::optional<RowReader> reader;
    std::size_t rows = 0;
    int number = 0;
    // One line at a time: the file is never held whole.
    for (std::string line; std::getline(in, line);) {
        const std::string_view text = ++number == 1 ? withoutByteOrderMark(line) : line;
        const std::string_view trimmed = trimBlanks(text);
        if (trimmed.empty() || trimmed.front() == '#') {
            continue;
        }
        if (!layout) {
            layout =
                makeLayout(splitFields(text, true), ParticleFileFormat::Csv, source, number, out);
            reader.emplace(*layout, source, out, std::span<const std::string>{});
        } else if (rows++ % parts == part) {
            reader->add(Line{text, number}, splitFields(text, true));
        } else {
            reader->skip();
        }
    }
    if (in.bad()) {
        throw Error(ErrorContext{source, 0, ""}, "cannot read the particle file");
    }
    if (rows == 0) {
        noParticles(source, number);
    }
    reader->finish();
    return out;
}

std::string particlesToCsv(const Particles& p) {
    fmt::memory_buffer out;
    // The material column only for a bed of several materials (or of another than the first), so
    // a bed of one material is written as before.
    bool materials = false;
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        materials = materials || p.material[i] != 0;
    }
    fmt::format_to(std::back_inserter(out), "id,x,y,z,radius,vx,vy,vz,wx,wy,wz,temperature{}\n",
                   materials ? ",material" : "");
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        fmt::format_to(std::back_inserter(out), "{}", p.id[i]);
        appendNumber(out, p.position[i].x, ',');
        appendNumber(out, p.position[i].y, ',');
        appendNumber(out, p.position[i].z, ',');
        appendNumber(out, p.radius[i], ',');
        for (const Vec3* v : {&p.velocity[i], &p.angular_velocity[i]}) {
            appendNumber(out, v->x, ',');
            appendNumber(out, v->y, ',');
            appendNumber(out, v->z, ',');
        }
        appendNumber(out, p.temperature[i], ',');
        if (materials) {
            fmt::format_to(std::back_inserter(out), ",{}", p.material[i]);
        }
        out.push_back('\n');
    }
    return fmt::to_string(out);
}

std::string particlesToDump(const Particles& p, long long timestep, const std::optional<Box>& box) {
    Box bounds;
    if (box) {
        bounds = *box;
    } else if (p.localCount() > 0) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        bounds = {{inf, inf, inf}, {-inf, -inf, -inf}};
        for (std::size_t i = 0; i < p.localCount(); ++i) {
            const Vec3 r{p.radius[i], p.radius[i], p.radius[i]};
            const Vec3 lo = p.position[i] - r;
            const Vec3 hi = p.position[i] + r;
            bounds.lo = {std::min(bounds.lo.x, lo.x), std::min(bounds.lo.y, lo.y),
                         std::min(bounds.lo.z, lo.z)};
            bounds.hi = {std::max(bounds.hi.x, hi.x), std::max(bounds.hi.y, hi.y),
                         std::max(bounds.hi.z, hi.z)};
        }
    }
    fmt::memory_buffer out;
    const auto put = [&](fmt::string_view format, auto&&... args) {
        fmt::vformat_to(std::back_inserter(out), format, fmt::make_format_args(args...));
    };
    put("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS ff ff ff\n", timestep,
        p.localCount());
    put("{:.17g} {:.17g}\n{:.17g} {:.17g}\n{:.17g} {:.17g}\n", bounds.lo.x, bounds.hi.x,
        bounds.lo.y, bounds.hi.y, bounds.lo.z, bounds.hi.z);
    put("ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius temperature\n");
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        put("{} {}", p.id[i], p.material[i] + 1);
        for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]}) {
            appendNumber(out, v->x, ' ');
            appendNumber(out, v->y, ' ');
            appendNumber(out, v->z, ' ');
        }
        appendNumber(out, p.radius[i], ' ');
        appendNumber(out, p.temperature[i], ' ');
        out.push_back('\n');
    }
    return fmt::to_string(out);
}

void writeParticlesCsv(const std::filesystem::path& file, const Particles& particles) {
    writeFileAtomic(file, particlesToCsv(particles));
}

void writeParticlesDump(const std::filesystem::path& file, const Particles& particles,
                        long long timestep, const std::optional<Box>& box) {
    writeFileAtomic(file, particlesToDump(particles, timestep, box));
}

} // namespace tdem
