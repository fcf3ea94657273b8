#include "tdem/io/Vtk.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/Numbers.hpp"

#include <algorithm>
#include <charconv>
#include <fmt/format.h>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

namespace tdem {
namespace {

using Buffer = fmt::memory_buffer;

template <class T, class Get>
void dataArray(Buffer& out, std::string_view type, std::string_view name, int components,
               const std::vector<T>& values, std::size_t count, Get get) {
    fmt::format_to(std::back_inserter(out),
                   "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                   "format=\"ascii\">\n",
                   type, name, components);
    for (std::size_t i = 0; i < count; ++i) {
        get(out, values[i]);
        out.push_back('\n');
    }
    fmt::format_to(std::back_inserter(out), "        </DataArray>\n");
}

void scalar(Buffer& out, double v) {
    fmt::format_to(std::back_inserter(out), "{:.17g}", v);
}
void vector(Buffer& out, const Vec3& v) {
    fmt::format_to(std::back_inserter(out), "{:.17g} {:.17g} {:.17g}", v.x, v.y, v.z);
}
void index(Buffer& out, std::uint32_t v) {
    fmt::format_to(std::back_inserter(out), "{}", v);
}

std::string xmlAttribute(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

/// The point data and points of vtpText, in its order: what a .pvtp declares its pieces hold.
struct PieceArray {
    const char* type;
    const char* name;
    int components;
};
constexpr PieceArray kPiecePointData[] = {
    {"Float64", "radius", 1}, {"Float64", "velocity", 3},    {"Float64", "angular_velocity", 3},
    {"Float64", "force", 3},  {"Float64", "temperature", 1}, {"Float64", "heat_flow", 1},
    {"UInt32", "id", 1}};
constexpr PieceArray kPiecePoints{"Float64", "position", 3};

void pieceArray(std::string& out, const PieceArray& a) {
    out += fmt::format("      <PDataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n",
                       a.type, a.name, a.components);
}

/// Piece `piece` of frame `frame`, relative to the frame's .pvtp ('/' on every system: the
/// files may be read elsewhere).
std::string pieceSource(const std::string& frame, int piece) {
    return fmt::format("{}/{}_{}.vtp", frame, frame, piece);
}

} // namespace

std::string vtpText(const Particles& p, double time) {
    const std::size_t n = p.localCount();
    Buffer out;
    const auto put = [&](fmt::string_view format, auto&&... args) {
        fmt::vformat_to(std::back_inserter(out), format, fmt::make_format_args(args...));
    };
    put("<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
        "  <PolyData>\n"
        "    <FieldData>\n"
        "      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{:.17g}</DataArray>\n"
        "    </FieldData>\n"
        "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        "      <PointData Scalars=\"temperature\" Vectors=\"velocity\">\n",
        time, n, n);
    dataArray(out, "Float64", "radius", 1, p.radius, n, scalar);
    dataArray(out, "Float64", "velocity", 3, p.velocity, n, vector);
    dataArray(out, "Float64", "angular_velocity", 3, p.angular_velocity, n, vector);
    dataArray(out, "Float64", "force", 3, p.force, n, vector);
    dataArray(out, "Float64", "temperature", 1, p.temperature, n, scalar);
    dataArray(out, "Float64", "heat_flow", 1, p.heat_flow, n, scalar);
    dataArray(out, "UInt32", "id", 1, p.id, n, index);
    put("      </PointData>\n      <Points>\n");
    dataArray(out, "Float64", "position", 3, p.position, n, vector);
    put("      </Points>\n      <Verts>\n");
    // One vertex per point: connectivity 0..n-1, offsets 1..n.
    put("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) {
        put("{}\n", i);
    }
    put("        </DataArray>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) {
        put("{}\n", i + 1);
    }
    put("        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
    return fmt::to_string(out);
}

void writeVtp(const std::filesystem::path& file, const Particles& particles, double time) {
    writeFileAtomic(file, vtpText(particles, time));
}

std::string pvtpText(const std::vector<std::string>& pieces) {
    std::string out = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                      "header_type=\"UInt64\">\n"
                      "  <PPolyData GhostLevel=\"0\">\n"
                      "    <PPointData Scalars=\"temperature\" Vectors=\"velocity\">\n";
    for (const PieceArray& a : kPiecePointData) {
        pieceArray(out, a);
    }
    out += "    </PPointData>\n    <PPoints>\n";
    pieceArray(out, kPiecePoints);
    out += "    </PPoints>\n";
    for (const std::string& piece : pieces) {
        out += fmt::format("    <Piece Source=\"{}\"/>\n", xmlAttribute(piece));
    }
    return out + "  </PPolyData>\n</VTKFile>\n";
}

std::string pvdText(const std::vector<VtkFrame>& frames) {
    std::string out = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                      "  <Collection>\n";
    for (const VtkFrame& frame : frames) {
        out +=
            fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        frame.time, xmlAttribute(frame.file));
    }
    return out + "  </Collection>\n</VTKFile>\n";
}

namespace {

/// The value of attribute `name` in the tag `tag` (the text between '<' and '>'), its entities
/// (those xmlAttribute() writes) replaced; nothing if the tag has none.
std::optional<std::string> attributeOf(std::string_view tag, std::string_view name) {
    const std::string key = fmt::format(" {}=\"", name);
    const std::size_t start = tag.find(key);
    if (start == std::string_view::npos) {
        return std::nullopt;
    }
    const std::size_t from = start + key.size();
    const std::size_t end = tag.find('"', from);
    if (end == std::string_view::npos) {
        return std::nullopt;
    }
    constexpr std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}};
    std::string value;
    for (std::size_t k = from; k < end; ++k) {
        const auto entity =
            std::find_if(std::begin(kEntities), std::end(kEntities),
                         [&](const auto& e) { return tag.substr(k).starts_with(e.first); });
        if (entity != std::end(kEntities)) {
            value += entity->second;
            k += entity->first.size() - 1;
        } else {
            value += tag[k];
        }
    }
    return value;
}

} // namespace

std::vector<VtkFrame> pvdFrames(std::string_view text, const std::string& source) {
    // Read by hand, not with std::regex (whose matcher recurses per character): each DataSet
    // tag, with its timestep and file.
    std::vector<VtkFrame> frames;
    const std::string_view open = "<DataSet ";
    for (std::size_t at = text.find(open); at != std::string_view::npos;
         at = text.find(open, at + open.size())) {
        const std::size_t close = text.find('>', at);
        const std::string_view tag =
            text.substr(at, close == std::string_view::npos ? close : close - at);
        const std::optional<std::string> timestep = attributeOf(tag, "timestep");
        const std::optional<std::string> file = attributeOf(tag, "file");
        const std::optional<double> time = timestep ? parseDouble(*timestep) : std::nullopt;
        if (!time || !file || close == std::string_view::npos) {
            throw Error(ErrorContext{source, 0, ""},
                        fmt::format("cannot resume the VTK series: DataSet {} has no readable "
                                    "timestep and file (delete the .pvd to start the series "
                                    "again)",
                                    frames.size() + 1));
        }
        frames.push_back({*time, *file});
    }
    return frames;
}

VtkSeries::VtkSeries(std::filesystem::path dir, std::string name)
    : m_dir(std::move(dir)), m_name(std::move(name)) {}

std::string VtkSeries::nextFrame() const {
    return fmt::format("{}_{:06}", m_name, m_next_index);
}

void VtkSeries::addFrame(double time, std::string file, bool write) {
    m_frames.push_back({time, std::move(file)});
    ++m_next_index;
    if (write) {
        writeFileAtomic(pvdPath(), pvdText(m_frames));
    }
}

std::filesystem::path VtkSeries::append(const Particles& particles, double time) {
    const std::string file = nextFrame() + ".vtp";
    std::filesystem::path path = m_dir / file;
    writeVtp(path, particles, time);
    addFrame(time, file, true);
    return path;
}

std::filesystem::path VtkSeries::pieceFolder() const {
    return m_dir / nextFrame();
}

std::filesystem::path VtkSeries::writePiece(int piece, const Particles& particles,
                                            double time) const {
    std::filesystem::path path = m_dir / pieceSource(nextFrame(), piece);
    writeVtp(path, particles, time);
    return path;
}

std::filesystem::path VtkSeries::appendIndex(int pieces, double time) {
    const std::string frame = nextFrame();
    std::vector<std::string> sources;
    sources.reserve(static_cast<std::size_t>(std::max(pieces, 0)));
    for (int k = 0; k < pieces; ++k) {
        sources.push_back(pieceSource(frame, k));
    }
    std::filesystem::path path = m_dir / (frame + ".pvtp");
    writeFileAtomic(path, pvtpText(sources));
    addFrame(time, frame + ".pvtp", true);
    return path;
}

void VtkSeries::countIndex(double time) {
    addFrame(time, nextFrame() + ".pvtp", false);
}

void VtkSeries::continueWith(std::vector<VtkFrame> frames) {
    // Frame files are numbered in order: go on after the highest one listed, so none is reused.
    const std::string prefix = m_name + "_";
    m_next_index = frames.size();
    for (const VtkFrame& frame : frames) {
        const std::string_view file = frame.file;
        if (!file.starts_with(prefix)) {
            continue;
        }
        std::size_t number = 0;
        const std::string_view digits = file.substr(prefix.size());
        const auto [end, error] =
            std::from_chars(digits.data(), digits.data() + digits.size(), number);
        if (error == std::errc{} && end != digits.data()) {
            m_next_index = std::max(m_next_index, number + 1);
        }
    }
    m_frames = std::move(frames);
}

std::size_t VtkSeries::resumeAt(double time) {
    continueWith({});
    std::ifstream in(pvdPath(), std::ios::binary);
    if (!in) {
        return 0;
    }
    std::ostringstream text;
    text << in.rdbuf();
    std::vector<VtkFrame> kept = pvdFrames(text.str(), pvdPath().string());
    std::erase_if(kept, [&](const VtkFrame& frame) { return !(frame.time <= time); });
    continueWith(std::move(kept));
    return m_frames.size();
}

} // namespace tdem
