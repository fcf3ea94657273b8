#include "tdem/io/Checkpoint.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <type_traits>

namespace tdem {
namespace {

// The payload is the in-memory bytes of doubles and integers: the format is little-endian
// IEEE-754, which every machine tdem targets is.
static_assert(std::endian::native == std::endian::little);
static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(TangentialHistory) == 4 * sizeof(double));
// A new wall shape needs its parameters below and a format version bump.
static_assert(std::variant_size_v<WallShape> == 2);

constexpr std::array<char, 8> kMagic{'T', 'D', 'E', 'M', 'C', 'K', 'P', 'T'};
// magic, version (u32), payload size (u64), payload checksum (u64)
constexpr std::size_t kFixedHeaderSize = 8 + 4 + 8 + 8;

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
    std::uint64_t hash = 14695981039346656037ull;
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ull;
    }
    return hash;
}

/// Appends values as raw little-endian bytes.
class ByteWriter {
public:
    std::string& bytes() noexcept { return m_bytes; }

    template <class T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        m_bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    void text(std::string_view s) {
        value<std::uint64_t>(s.size());
        m_bytes.append(s);
    }
    void tag(std::string_view four) { m_bytes.append(four); }
    template <class T>
    void array(const std::vector<T>& a) {
        static_assert(std::is_trivially_copyable_v<T>);
        value<std::uint32_t>(sizeof(T));
        value<std::uint64_t>(a.size());
        m_bytes.append(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(T));
    }

private:
    std::string m_bytes;
};

/// Reads what ByteWriter wrote, checking every length against the bytes left, so a corrupt count
/// can never make it allocate more than the file holds. `truncated` turns any shortfall into the
/// message that the file ends in the current section.
class ByteReader {
public:
    ByteReader(std::string_view bytes, const std::filesystem::path& path, bool truncated)
        : m_bytes(bytes), m_path(path), m_truncated(truncated) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(ErrorContext{m_path.string(), 0, ""},
                    "bad checkpoint: " + what + " (in section '" + m_section + "')");
    }

    void section(std::string_view four, const char* name) {
        m_section = name;
        need(four.size());
        if (m_bytes.substr(m_pos, four.size()) != four) {
            fail("expected the section marker '" + std::string(four) + "'");
        }
        m_pos += four.size();
    }
    template <class T>
    T value() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, m_bytes.data() + m_pos, sizeof(T));
        m_pos += sizeof(T);
        return v;
    }
    std::string text(const char* what) {
        const auto length = value<std::uint64_t>();
        checkFits(length, 1, what);
        std::string s(m_bytes.substr(m_pos, length));
        m_pos += length;
        return s;
    }
    /// A count of items of at least `min_bytes` each, checked against what is left.
    std::uint64_t count(std::size_t min_bytes, const char* what) {
        const auto n = value<std::uint64_t>();
        checkFits(n, min_bytes, what);
        return n;
    }
    template <class T>
    std::vector<T> array(const char* what) {
        const auto [size, n] = arrayHeader(what);
        if (size != sizeof(T)) {
            fail(std::string(what) + " has elements of " + std::to_string(size) +
                 " bytes, expected " + std::to_string(sizeof(T)));
        }
        std::vector<T> a(n);
        if (n > 0) {
            std::memcpy(a.data(), m_bytes.data() + m_pos, n * sizeof(T));
        }
        m_pos += n * sizeof(T);
        return a;
    }
    /// An array's bytes left in place: element size, count and a view of the data.
    struct RawArray {
        std::uint32_t element_size;
        std::uint64_t count;
        std::string_view bytes;
    };
    RawArray rawArray(const char* what) {
        const auto [size, n] = arrayHeader(what);
        const RawArray a{size, n, m_bytes.substr(m_pos, n * size)};
        m_pos += n * size;
        return a;
    }
    bool atEnd() const noexcept { return m_pos == m_bytes.size(); }
    const std::string& sectionName() const noexcept { return m_section; }

private:
    std::pair<std::uint32_t, std::uint64_t> arrayHeader(const char* what) {
        const auto size = value<std::uint32_t>();
        if (size == 0) {
            fail(std::string(what) + " has elements of 0 bytes");
        }
        const auto n = value<std::uint64_t>();
        checkFits(n, size, what);
        return {size, n};
    }
    void need(std::size_t n) const {
        if (m_bytes.size() - m_pos < n) {
            if (m_truncated) {
                throw Error(ErrorContext{m_path.string(), 0, ""},
                            "bad checkpoint: the file is truncated: it ends in section '" +
                                m_section + "'");
            }
            fail("a value runs past the end of the payload");
        }
    }
    void checkFits(std::uint64_t n, std::size_t each, const char* what) const {
        const std::size_t left = m_bytes.size() - m_pos;
        if (n > left / each) {
            if (m_truncated) {
                need(left + 1);
            }
            fail(std::string(what) + ": count " + std::to_string(n) + " of " +
                 std::to_string(each) + "-byte items does not fit in the " + std::to_string(left) +
                 " bytes left");
        }
    }

    std::string_view m_bytes;
    const std::filesystem::path& m_path;
    bool m_truncated;
    std::size_t m_pos = 0;
    std::string m_section = "payload";
};

constexpr std::size_t kMaterialFields = 7;

std::array<double, kMaterialFields> materialFields(const Material& m) noexcept {
    return {m.density,  m.youngs_modulus, m.poisson_ratio, m.restitution,
            m.friction, m.conductivity,   m.heat_capacity};
}

struct SavedWall {
    std::string name;
    WallShape shape;
    std::uint16_t material = 0;
    Vec3 force;
};

/// The whole file, parsed and structurally checked; particle arrays stay views into `bytes`, so
/// a Checkpoint is filled in place and never moved.
struct Checkpoint {
    std::string bytes;
    CheckpointHeader header;
    double time = 0.0;
    std::uint64_t steps = 0;
    double dt = 0.0;
    Vec3 gravity;
    std::vector<std::array<double, kMaterialFields>> materials;
    std::uint64_t particle_count = 0;
    std::vector<ByteReader::RawArray> arrays;
    std::vector<SavedWall> walls;
    NeighborList neighbors;
    NeighborList::Reference reference;
};

std::size_t arrayCount(const Particles& particles) {
    std::size_t count = 0;
    particles.forEachArray([&](auto&) { ++count; });
    return count;
}

void writePayload(ByteWriter& out, const CheckpointHeader& header, const DemSolver& solver) {
    out.tag("HEAD");
    out.text(header.stage);
    out.value<std::uint64_t>(header.progress.size());
    for (const auto& [key, value] : header.progress) {
        out.text(key);
        out.value(value);
    }
    out.text(header.case_toml);
    out.text(header.rng_state);

    out.tag("CLCK");
    out.value(solver.time());
    out.value(solver.stepCount());
    out.value(solver.dt());
    out.value(solver.settings().gravity);

    out.tag("MATS");
    out.value<std::uint64_t>(solver.materials().size());
    for (const Material& m : solver.materials()) {
        out.value(materialFields(m));
    }

    out.tag("PART");
    const Particles& particles = solver.particles();
    out.value<std::uint64_t>(particles.size());
    out.value<std::uint64_t>(arrayCount(particles));
    particles.forEachArray([&](const auto& array) { out.array(array); });

    out.tag("WALL");
    out.value<std::uint64_t>(solver.walls().size());
    for (const Wall& wall : solver.walls().walls) {
        out.text(wall.name);
        out.value<std::uint32_t>(static_cast<std::uint32_t>(wall.shape.index()));
        if (const auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
            out.value(plane->point);
            out.value(plane->normal);
            out.value(plane->velocity);
        } else {
            const auto& cylinder = std::get<CylinderWall>(wall.shape);
            out.value(cylinder.center_x);
            out.value(cylinder.center_y);
            out.value(cylinder.radius);
        }
        out.value(wall.material);
        out.value(wall.force);
    }

    out.tag("NBRS");
    const NeighborList& list = solver.neighbors();
    const NeighborList::Reference reference = list.reference();
    out.value(reference.skin);
    out.value<std::uint64_t>(reference.builds);
    out.array(list.row_start);
    out.array(list.neighbor);
    out.array(list.history);
    out.value<std::uint64_t>(list.walls.size());
    for (const NeighborList::WallEntries& entries : list.walls) {
        out.array(entries.particle);
        out.array(entries.history);
    }
    out.value(reference.moved);
    out.value(reference.extent);
    out.array(reference.wall_points);
    out.tag("END.");
}

/// row_start-style offsets: n + 1 entries from 0, ascending, ending at `total`. (n + 1 is 0 for a
/// particle count of 2^64 - 1: the emptiness test keeps front() off an empty array.)
bool validOffsets(const std::vector<std::uint32_t>& start, std::uint64_t n, std::size_t total) {
    if (start.empty() || start.size() != n + 1 || start.front() != 0 || start.back() != total) {
        return false;
    }
    return std::is_sorted(start.begin(), start.end());
}

void checkNeighbors(ByteReader& in, const Checkpoint& c) {
    const NeighborList& list = c.neighbors;
    const std::uint64_t n = c.particle_count;
    const std::size_t entries = list.neighbor.size();
    if (!validOffsets(list.row_start, n, entries) || list.history.size() != entries) {
        in.fail("the pair rows do not match " + std::to_string(n) + " particles and " +
                std::to_string(entries) + " entries");
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            const bool ascending =
                e == list.row_start[i] || list.neighbor[e - 1] < list.neighbor[e];
            if (list.neighbor[e] <= i || list.neighbor[e] >= n || !ascending) {
                in.fail("pair entry " + std::to_string(e) + " of particle " + std::to_string(i) +
                        " names particle " + std::to_string(list.neighbor[e]));
            }
        }
    }
    if (list.walls.size() != c.walls.size()) {
        in.fail("wall lists for " + std::to_string(list.walls.size()) + " walls, but " +
                std::to_string(c.walls.size()) + " walls");
    }
    for (std::size_t w = 0; w < list.walls.size(); ++w) {
        const auto& particle = list.walls[w].particle;
        const bool ascending = std::adjacent_find(particle.begin(), particle.end(),
                                                  std::greater_equal<>()) == particle.end();
        if (particle.size() != list.walls[w].history.size() || !ascending ||
            (!particle.empty() && particle.back() >= n)) {
            in.fail("the contact list of wall '" + c.walls[w].name + "' is inconsistent");
        }
    }
    if (!(c.reference.moved >= 0.0 && c.reference.moved <= c.reference.skin) ||
        !(c.reference.extent >= 0.0) || !std::isfinite(c.reference.extent)) {
        in.fail("the rebuild reference (displacement bound " + std::to_string(c.reference.moved) +
                " m, extent " + std::to_string(c.reference.extent) +
                " m) is not valid for the skin " + std::to_string(c.reference.skin) + " m");
    }
    if (c.reference.wall_points.size() != c.walls.size()) {
        in.fail("the rebuild reference does not match the wall count");
    }
}

void readPayload(ByteReader& in, Checkpoint& c) {
    in.section("HEAD", "header");
    c.header.stage = in.text("stage name");
    const std::uint64_t progress = in.count(16, "progress entries");
    for (std::uint64_t k = 0; k < progress; ++k) {
        std::string key = in.text("progress key");
        c.header.progress.emplace_back(std::move(key), in.value<double>());
    }
    c.header.case_toml = in.text("case text");
    c.header.rng_state = in.text("random generator state");

    in.section("CLCK", "clock");
    c.time = in.value<double>();
    c.steps = in.value<std::uint64_t>();
    c.dt = in.value<double>();
    c.gravity = in.value<Vec3>();

    in.section("MATS", "materials");
    const std::uint64_t materials = in.count(kMaterialFields * sizeof(double), "materials");
    for (std::uint64_t m = 0; m < materials; ++m) {
        c.materials.push_back(in.value<std::array<double, kMaterialFields>>());
    }

    in.section("PART", "particles");
    c.particle_count = in.value<std::uint64_t>();
    const std::uint64_t arrays = in.count(12, "particle arrays");
    for (std::uint64_t a = 0; a < arrays; ++a) {
        c.arrays.push_back(in.rawArray("a particle array"));
        if (c.arrays.back().count != c.particle_count) {
            in.fail("particle array " + std::to_string(a) + " has " +
                    std::to_string(c.arrays.back().count) + " elements for " +
                    std::to_string(c.particle_count) + " particles");
        }
    }

    in.section("WALL", "walls");
    const std::uint64_t walls = in.count(8 + 4 + 24 + 2 + 24, "walls");
    for (std::uint64_t w = 0; w < walls; ++w) {
        SavedWall wall;
        wall.name = in.text("wall name");
        const auto shape = in.value<std::uint32_t>();
        if (shape == 0) {
            const Vec3 point = in.value<Vec3>();
            const Vec3 normal = in.value<Vec3>();
            wall.shape = PlaneWall{point, normal, in.value<Vec3>()};
        } else if (shape == 1) {
            const double x = in.value<double>();
            const double y = in.value<double>();
            wall.shape = CylinderWall{x, y, in.value<double>()};
        } else {
            in.fail("wall '" + wall.name + "' has unknown shape " + std::to_string(shape));
        }
        wall.material = in.value<std::uint16_t>();
        wall.force = in.value<Vec3>();
        c.walls.push_back(std::move(wall));
    }

    in.section("NBRS", "neighbour list");
    c.reference.skin = in.value<double>();
    c.reference.builds = in.value<std::uint64_t>();
    NeighborList& list = c.neighbors;
    list.row_start = in.array<std::uint32_t>("row starts");
    list.neighbor = in.array<std::uint32_t>("neighbours");
    list.history = in.array<TangentialHistory>("pair histories");
    const std::uint64_t wall_lists = in.count(24, "wall lists");
    for (std::uint64_t w = 0; w < wall_lists; ++w) {
        NeighborList::WallEntries entries;
        entries.particle = in.array<std::uint32_t>("wall contact particles");
        entries.history = in.array<TangentialHistory>("wall contact histories");
        list.walls.push_back(std::move(entries));
    }
    c.reference.moved = in.value<double>();
    c.reference.extent = in.value<double>();
    c.reference.wall_points = in.array<Vec3>("reference wall points");
    in.section("END.", "end");
    if (!in.atEnd()) {
        in.fail("bytes follow the end marker");
    }
    checkNeighbors(in, c);
}

void readCheckpoint(const std::filesystem::path& path, Checkpoint& c) {
    const ErrorContext context{path.string(), 0, ""};
    std::ifstream file(path, std::ios::binary);
    if (!file || std::filesystem::is_directory(path)) {
        throw Error(context, "cannot open the checkpoint");
    }
    c.bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    const std::string& bytes = c.bytes;
    if (file.bad()) {
        throw Error(context, "cannot read the checkpoint");
    }
    if (bytes.size() < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
        throw Error(context, "not a tdem checkpoint (the file does not start with 'TDEMCKPT')");
    }
    if (bytes.size() < kFixedHeaderSize) {
        throw Error(context, "bad checkpoint: the file is truncated: it ends in the fixed header");
    }
    std::uint32_t version = 0;
    std::uint64_t payload_size = 0;
    std::uint64_t checksum = 0;
    std::memcpy(&version, bytes.data() + 8, 4);
    std::memcpy(&payload_size, bytes.data() + 12, 8);
    std::memcpy(&checksum, bytes.data() + 20, 8);
    if (version != kCheckpointVersion) {
        throw Error(context, "unsupported checkpoint version " + std::to_string(version) +
                                 " (this tdem reads version " + std::to_string(kCheckpointVersion) +
                                 "): resume with the tdem that wrote it, or start the run again");
    }
    const std::string_view payload = std::string_view(bytes).substr(kFixedHeaderSize);
    if (payload.size() < payload_size) {
        // Parse what is there to say where the file ends; the reader throws when it runs out.
        ByteReader partial(payload, path, true);
        readPayload(partial, c);
        throw Error(context, "bad checkpoint: the file is truncated");
    }
    if (payload.size() > payload_size) {
        throw Error(context, "bad checkpoint: sizes inconsistent: the header gives a payload of " +
                                 std::to_string(payload_size) + " bytes but " +
                                 std::to_string(payload.size()) + " follow");
    }
    if (fnv1a64(payload) != checksum) {
        throw Error(context, "bad checkpoint: checksum mismatch (the file is corrupt); resume "
                             "from an older checkpoint");
    }
    ByteReader in(payload, path, false);
    readPayload(in, c);
}

[[noreturn]] void mismatch(const std::filesystem::path& path, const std::string& what) {
    throw Error(ErrorContext{path.string(), 0, ""},
                "the checkpoint does not fit this case: " + what +
                    "; resume with the case the checkpoint was written from");
}

std::string wallShapeName(std::size_t index) {
    return index == 0 ? "plane" : "cylinder";
}

void checkFits(const std::filesystem::path& path, const Checkpoint& c, DemSolver& solver) {
    Particles& particles = solver.particles();
    if (c.particle_count != particles.size() || particles.size() != particles.localCount()) {
        mismatch(path, "it holds " + std::to_string(c.particle_count) + " particles, the solver " +
                           std::to_string(particles.size()));
    }
    if (c.arrays.size() != arrayCount(particles)) {
        mismatch(path, "it holds " + std::to_string(c.arrays.size()) +
                           " particle arrays, this tdem has " +
                           std::to_string(arrayCount(particles)));
    }
    std::size_t a = 0;
    particles.forEachArray([&](auto& array) {
        using T = typename std::decay_t<decltype(array)>::value_type;
        if (c.arrays[a].element_size != sizeof(T)) {
            mismatch(path, "particle array " + std::to_string(a) + " has " +
                               std::to_string(c.arrays[a].element_size) +
                               "-byte elements, this tdem " + std::to_string(sizeof(T)));
        }
        ++a;
    });
    const Walls& walls = solver.walls();
    if (c.walls.size() != walls.size()) {
        mismatch(path, "it holds " + std::to_string(c.walls.size()) + " walls, the solver " +
                           std::to_string(walls.size()));
    }
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const Wall& wall = walls.walls[w];
        if (c.walls[w].name != wall.name || c.walls[w].shape.index() != wall.shape.index()) {
            mismatch(path, "wall " + std::to_string(w) + " is the " +
                               wallShapeName(c.walls[w].shape.index()) + " '" + c.walls[w].name +
                               "' there, the " + wallShapeName(wall.shape.index()) + " '" +
                               wall.name + "' here");
        }
        if (c.walls[w].material >= solver.materials().size()) {
            mismatch(path, "wall '" + wall.name + "' uses an undefined material");
        }
    }
    if (c.materials.size() != solver.materials().size()) {
        mismatch(path, std::to_string(c.materials.size()) + " materials there, " +
                           std::to_string(solver.materials().size()) + " here");
    }
    for (std::size_t m = 0; m < c.materials.size(); ++m) {
        if (c.materials[m] != materialFields(solver.materials()[m])) {
            mismatch(path, "material " + std::to_string(m) + " differs");
        }
    }
    if (c.dt != solver.dt()) {
        mismatch(path, "dt = " + std::to_string(c.dt) + " s there, " + std::to_string(solver.dt()) +
                           " s here");
    }
    if (!(c.gravity == solver.settings().gravity)) {
        mismatch(path, "gravity differs");
    }
    if (c.reference.skin < solver.settings().skin ||
        c.reference.skin > solver.settings().max_skin) {
        mismatch(path, "the neighbour skin is outside this case's range");
    }
}

} // namespace

std::optional<double> CheckpointHeader::progressValue(std::string_view key) const {
    for (const auto& [name, value] : progress) {
        if (name == key) {
            return value;
        }
    }
    return std::nullopt;
}

void writeCheckpoint(const std::filesystem::path& path, const CheckpointHeader& header,
                     const DemSolver& solver) {
    ByteWriter out;
    // The fixed header is written as zeros and filled in once the payload's size and checksum
    // are known, so the payload is built in place and never copied.
    out.bytes().append(kMagic.data(), kMagic.size());
    out.value(kCheckpointVersion);
    out.value<std::uint64_t>(0);
    out.value<std::uint64_t>(0);
    writePayload(out, header, solver);
    std::string& bytes = out.bytes();
    const std::string_view payload = std::string_view(bytes).substr(kFixedHeaderSize);
    const std::uint64_t payload_size = payload.size();
    const std::uint64_t checksum = fnv1a64(payload);
    std::memcpy(bytes.data() + 12, &payload_size, 8);
    std::memcpy(bytes.data() + 20, &checksum, 8);
    writeFileAtomic(path, std::string_view(bytes));
}

CheckpointHeader readCheckpointHeader(const std::filesystem::path& path) {
    Checkpoint c;
    readCheckpoint(path, c);
    return std::move(c.header);
}

CheckpointHeader restoreCheckpoint(const std::filesystem::path& path, DemSolver& solver) {
    Checkpoint c;
    readCheckpoint(path, c);
    checkFits(path, c, solver);
    // Everything is checked: from here on nothing throws, so a failed restore leaves the solver
    // as it was.
    std::size_t a = 0;
    solver.particles().forEachArray([&](auto& array) {
        if (!array.empty()) {
            std::memcpy(static_cast<void*>(array.data()), c.arrays[a].bytes.data(),
                        c.arrays[a].bytes.size());
        }
        ++a;
    });
    Walls& walls = solver.walls();
    for (std::size_t w = 0; w < walls.size(); ++w) {
        walls.walls[w].shape = c.walls[w].shape;
        walls.walls[w].material = c.walls[w].material;
        walls.walls[w].force = c.walls[w].force;
    }
    c.neighbors.restoreReference(std::move(c.reference));
    solver.restoreState(c.time, c.steps, std::move(c.neighbors));
    return std::move(c.header);
}

std::filesystem::path checkpointPath(const std::filesystem::path& folder, std::uint64_t steps) {
    std::string digits = std::to_string(steps);
    digits.insert(0, 20 - digits.size(), '0');
    return folder / ("checkpoint-" + digits + std::string(kCheckpointExtension));
}

namespace {

/// Checkpoint files in `folder`, greatest name first.
std::vector<std::filesystem::path> checkpointFiles(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        if (entry.is_regular_file(error) &&
            entry.path().extension().string() == kCheckpointExtension) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
        return a.filename().string() > b.filename().string();
    });
    return files;
}

} // namespace

std::optional<std::filesystem::path> newestValidCheckpoint(const std::filesystem::path& folder,
                                                           const CheckpointWarning& warn) {
    for (const std::filesystem::path& file : checkpointFiles(folder)) {
        try {
            Checkpoint c;
            readCheckpoint(file, c);
            return file;
        } catch (const Error& e) {
            if (warn) {
                warn(file, e.what());
            }
        }
    }
    return std::nullopt;
}

void pruneCheckpoints(const std::filesystem::path& folder, std::size_t keep) {
    const std::vector<std::filesystem::path> files = checkpointFiles(folder);
    for (std::size_t k = std::max<std::size_t>(keep, 1); k < files.size(); ++k) {
        std::error_code ignored;
        std::filesystem::remove(files[k], ignored);
    }
}

} // namespace tdem
