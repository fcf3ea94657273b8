#include "tdem/io/ParticleFile.hpp"

#include "TestFiles.hpp"
#include "tdem/core/Error.hpp"

#include <cstring>
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <vector>

namespace tdem {
namespace {

const std::filesystem::path data_dir = TDEM_TEST_DATA_DIR;

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(const Vec3& a, const Vec3& b) {
    return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

/// A bed whose numbers use every bit: positions near 0.1 m, pairs overlapping by ~1e-8 m,
/// velocities and temperatures of full-precision random doubles, ids out of order. The pairs sit
/// on a 10 mm lattice, jittered by up to 0.5 mm, so that only partners touch (a reader refuses
/// spheres that overlap more than a real bed's).
Particles awkwardBed() {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Particles p;
    const double radius = 0.002;
    for (int k = 0; k < 100; ++k) {
        const Vec3 site{0.08 + 0.01 * (k % 5), 0.08 + 0.01 * (k / 5 % 5), 0.08 + 0.01 * (k / 25)};
        const Vec3 centre = site + 5e-4 * Vec3{unit(rng), unit(rng), unit(rng)};
        const double radius_a = radius * (1.0 + 1e-3 * unit(rng));
        const double radius_b = radius * (1.0 + 1e-3 * unit(rng));
        // The partner touches with an overlap of 1e-8 m along x.
        const Vec3 partner = centre + Vec3{radius_a + radius_b - 1.0e-8, 0.0, 0.0};
        for (const auto& [position, r] : {std::pair{centre, radius_a}, {partner, radius_b}}) {
            const std::size_t i = p.add(position, r, 0, 300.0 + 200.0 * unit(rng));
            p.id[i] = static_cast<std::uint32_t>(7919 * (i + 1) % 100003);
            p.velocity[i] = {unit(rng), 1e-300 * unit(rng), -0.0};
            p.angular_velocity[i] = {1e5 * unit(rng), unit(rng), 5e-324};
        }
    }
    return p;
}

void expectBitIdentical(const Particles& a, const Particles& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.id[i], b.id[i]);
        EXPECT_TRUE(sameBits(a.position[i], b.position[i])) << i;
        EXPECT_TRUE(sameBits(a.velocity[i], b.velocity[i])) << i;
        EXPECT_TRUE(sameBits(a.angular_velocity[i], b.angular_velocity[i])) << i;
        EXPECT_TRUE(sameBits(a.radius[i], b.radius[i])) << i;
        EXPECT_TRUE(sameBits(a.temperature[i], b.temperature[i])) << i;
        EXPECT_EQ(b.material[i], 0);
    }
}

double overlap(const Particles& p, std::size_t i, std::size_t j) {
    return p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]);
}

TEST(ParticleFile, CsvRoundTripIsBitIdentical) {
    const Particles bed = awkwardBed();
    const ParticleFileContents read = parseParticleText(particlesToCsv(bed), "state.csv");
    EXPECT_EQ(read.format, ParticleFileFormat::Csv);
    EXPECT_TRUE(read.has_id && read.has_velocity && read.has_angular_velocity &&
                read.has_temperature);
    expectBitIdentical(bed, read.particles);
    // The contacts survive: each pair's overlap (~1e-8 m) is exactly what it was.
    for (std::size_t i = 0; i < bed.size(); i += 2) {
        EXPECT_TRUE(sameBits(overlap(read.particles, i, i + 1), overlap(bed, i, i + 1)));
        EXPECT_NEAR(overlap(bed, i, i + 1), 1e-8, 1e-15); // rounding of 0.1 m values: ~1e-17
    }
}

TEST(ParticleFile, SevenDigitsWouldDestroyTheContacts) {
    // Why 17 digits: LIGGGHTS' default 7-digit output moves centres by up to 5e-8 m at 0.1 m,
    // more than the overlaps themselves. This guards the round-trip test's premise.
    const Particles bed = awkwardBed();
    double worst = 0.0;
    for (std::size_t i = 0; i < bed.size(); i += 2) {
        Particles coarse;
        for (std::size_t k : {i, i + 1}) {
            const Vec3& r = bed.position[k];
            const auto round7 = [](double v) { return std::stod(fmt::format("{:.7g}", v)); };
            coarse.add({round7(r.x), round7(r.y), round7(r.z)}, bed.radius[k]);
        }
        worst = std::max(worst, std::abs(overlap(coarse, 0, 1) - overlap(bed, i, i + 1)));
    }
    EXPECT_GT(worst, 1e-9);
}

TEST(ParticleFile, DumpRoundTripIsBitIdentical) {
    const Particles bed = awkwardBed();
    const ParticleFileContents read = parseParticleText(particlesToDump(bed, 12345), "state.dump");
    EXPECT_EQ(read.format, ParticleFileFormat::LammpsDump);
    EXPECT_EQ(read.timestep, 12345);
    ASSERT_TRUE(read.box);
    EXPECT_TRUE(read.has_velocity && read.has_angular_velocity && read.has_temperature);
    EXPECT_EQ(read.ignored_columns, std::vector<std::string>{"type"});
    expectBitIdentical(bed, read.particles);
}

TEST(ParticleFile, FileRoundTripThroughDisk) {
    test::TempDir dir("particles");
    const Particles bed = awkwardBed();
    writeParticlesCsv(dir / "state.csv", bed);
    writeParticlesDump(dir / "state.dump", bed, 7);
    expectBitIdentical(bed, readParticleFile(dir / "state.csv").particles);
    expectBitIdentical(bed, readParticleFile(dir / "state.dump").particles);
}

// A rank's share of a run's bed file (readParticleCsvRows, what a resumed heat stage reads under
// MPI): part p of 3 is rows p, p + 3, ... of the file, bit for bit; the parts together are the
// file; ids without an id column are the row's, whichever part reads it.
TEST(ParticleFile, CsvRowsOfEachPartAreTheFilesRowsBitForBit) {
    test::TempDir dir("particle-rows");
    const Particles bed = awkwardBed();
    writeParticlesCsv(dir / "state.csv", bed);
    std::size_t total = 0;
    for (std::size_t part = 0; part < 3; ++part) {
        const Particles rows = readParticleCsvRows(dir / "state.csv", part, 3).particles;
        Particles expected;
        for (std::size_t k = part; k < bed.size(); k += 3) {
            const std::size_t i =
                expected.add(bed.position[k], bed.radius[k], 0, bed.temperature[k]);
            expected.id[i] = bed.id[k];
            expected.velocity[i] = bed.velocity[k];
            expected.angular_velocity[i] = bed.angular_velocity[k];
        }
        expectBitIdentical(expected, rows);
        total += rows.size();
    }
    EXPECT_EQ(total, bed.size());
    test::writeText(dir / "no-ids.csv", "x,y,z,radius\n0,0,0,0.1\n1,0,0,0.1\n2,0,0,0.1\n");
    const Particles second = readParticleCsvRows(dir / "no-ids.csv", 1, 2).particles;
    ASSERT_EQ(second.size(), 1U);
    EXPECT_EQ(second.id[0], 1U);
    // More parts than rows: a part may be empty.
    EXPECT_TRUE(readParticleCsvRows(dir / "no-ids.csv", 5, 8).particles.empty());
}

// A bad row is found by the part that reads it, and named by its line; the other parts pass
// over it (readBedShare makes its error every rank's).
TEST(ParticleFile, CsvRowsNameTheBadRowOfTheirPart) {
    test::TempDir dir("particle-rows-bad");
    test::writeText(dir / "bed.csv", "# a bed\nx,y,z,radius\n0,0,0,0.1\n1,0,abc,0.1\n");
    EXPECT_NO_THROW(readParticleCsvRows(dir / "bed.csv", 0, 2));
    try {
        readParticleCsvRows(dir / "bed.csv", 1, 2);
        FAIL() << "no error for the bad row";
    } catch (const Error& e) {
        EXPECT_EQ(e.context().line, 4) << e.what();
        EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos) << e.what();
    }
    test::writeText(dir / "empty.csv", "x,y,z,radius\n");
    EXPECT_THROW(readParticleCsvRows(dir / "empty.csv", 0, 2), Error);
}

TEST(ParticleFile, ReadsTheLastSnapshotOfALiggghtsDump) {
    const ParticleFileContents read = readParticleFile(data_dir / "liggghts-two-snapshots.dump");
    EXPECT_EQ(read.timestep, 200000);
    ASSERT_EQ(read.particles.size(), 3u);
    const Particles& p = read.particles;
    // Row order of the file is kept: ids 3, 1, 2.
    EXPECT_EQ(p.id[0], 3u);
    EXPECT_EQ(p.id[1], 1u);
    EXPECT_EQ(p.id[2], 2u);
    EXPECT_EQ(p.position[0], (Vec3{-0.009, 0.002, 0.0019999}));
    EXPECT_EQ(p.velocity[0], (Vec3{1e-3, -2e-3, 3e-3}));
    EXPECT_EQ(p.angular_velocity[0], (Vec3{0.5, -0.25, 0.125}));
    EXPECT_EQ(p.radius[2], 0.0025);
    EXPECT_FALSE(read.has_temperature);
    EXPECT_EQ(p.temperature[0], 0.0);
    ASSERT_TRUE(read.box);
    EXPECT_EQ(read.box->lo, (Vec3{-0.0305, -0.0305, 0.0}));
    EXPECT_EQ(read.box->hi, (Vec3{0.0305, 0.0305, 0.4}));
    EXPECT_EQ(read.ignored_columns,
              (std::vector<std::string>{"type", "ix", "iy", "iz", "fx", "fy", "fz"}));
}

TEST(ParticleFile, CsvColumnsInAnyOrderWithCommentsAndCrlf) {
    const ParticleFileContents read = readParticleFile(data_dir / "bed-any-order.csv");
    ASSERT_EQ(read.particles.size(), 2u);
    EXPECT_EQ(read.particles.position[1], (Vec3{0.0, 0.0, 0.006}));
    EXPECT_EQ(read.particles.temperature[1], 350.5);
    EXPECT_EQ(read.particles.id[1], 1u); // no id column: ids by row
    EXPECT_FALSE(read.has_id || read.has_velocity);

    const ParticleFileContents crlf =
        parseParticleText("x,y,z,radius\r\n1,2,3,0.5\r\n+4,5e-1,-6,.25\r\n", "crlf.csv");
    ASSERT_EQ(crlf.particles.size(), 2u);
    const ParticleFileContents bom =
        parseParticleText("\xEF\xBB\xBFx,y,z,radius,temperature\n1,2,3,0.5,0\n", "bom.csv");
    EXPECT_EQ(bom.particles.position[0], (Vec3{1.0, 2.0, 3.0}));
    EXPECT_EQ(bom.particles.temperature[0], 0.0); // 0 K: written before any heat stage
    EXPECT_EQ(crlf.particles.position[1], (Vec3{4.0, 0.5, -6.0}));
    EXPECT_EQ(crlf.particles.radius[1], 0.25);
}

TEST(ParticleFile, ReadsYadeText) {
    const ParticleFileContents read = parseParticleText(
        "#format x_y_z_r\n# exported by yade\n0.01 0.02 0.03 0.002\n-1e-3\t0 4.5e-3 0.0025\n",
        "yade.txt");
    EXPECT_EQ(read.format, ParticleFileFormat::YadeText);
    ASSERT_EQ(read.particles.size(), 2u);
    EXPECT_EQ(read.particles.position[1], (Vec3{-1e-3, 0.0, 4.5e-3}));
    EXPECT_EQ(read.particles.radius[1], 0.0025);
}

TEST(ParticleFile, FormatIsDetectedFromTheFirstLine) {
    EXPECT_EQ(detectParticleFileFormat("\n  ITEM: TIMESTEP\n0\n"), ParticleFileFormat::LammpsDump);
    EXPECT_EQ(detectParticleFileFormat("\xEF\xBB\xBF#format x_y_z_r\n"),
              ParticleFileFormat::YadeText);
    EXPECT_EQ(detectParticleFileFormat(""), ParticleFileFormat::Csv);
    // A comment that merely starts with the letters of the marker is a CSV comment.
    const char* csv = "#formatted by hand\nx,y,z,radius\n0,0,0,1\n";
    EXPECT_EQ(detectParticleFileFormat(csv), ParticleFileFormat::Csv);
    EXPECT_EQ(parseParticleText(csv, "bed.csv").particles.size(), 1u);
}

TEST(ParticleFile, DumpWithDiameterAndLiggghtsTemperature) {
    const ParticleFileContents read = parseParticleText(
        "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z diameter f_Temp[0]\n"
        "9 1 2 3 0.004 321.5\n",
        "t.dump");
    EXPECT_EQ(read.particles.radius[0], 0.002);
    EXPECT_EQ(read.particles.temperature[0], 321.5);
    EXPECT_EQ(read.particles.id[0], 9u);
    EXPECT_FALSE(read.box);
}

struct BadParticles {
    const char* what;
    const char* text;
    int line;
    std::vector<std::string> expected;
};

class BadParticleFile : public testing::TestWithParam<BadParticles> {};

TEST_P(BadParticleFile, NamesLineAndProblem) {
    const BadParticles& bad = GetParam();
    try {
        parseParticleText(bad.text, "bed.txt");
        FAIL() << "no error for: " << bad.what;
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.context().line, bad.line) << message;
        EXPECT_NE(message.find("bed.txt:" + std::to_string(bad.line) + ":"), std::string::npos)
            << message;
        for (const std::string& part : bad.expected) {
            EXPECT_NE(message.find(part), std::string::npos)
                << "'" << part << "' missing from: " << message;
        }
    }
}

const BadParticles bad_particle_files[] = {
    {"non-numeric",
     "x,y,z,radius\n0,0,0,1\n0,0,abc,0.1\n",
     3,
     {"'z'", "column 3", "'abc'", "expected a number"}},
    {"empty field", "x,y,z,radius\n0,,0,0.1\n", 2, {"'y'", "empty field"}},
    {"NaN", "x,y,z,radius\n0,0,nan,0.1\n", 2, {"'z'", "finite"}},
    {"infinity", "x,y,z,radius\n0,0,0,inf\n", 2, {"'radius'", "finite"}},
    {"zero radius", "x,y,z,radius\n0,0,0,0\n", 2, {"'radius'", "radius > 0"}},
    {"negative radius", "# c\nx,y,z,radius\n0,0,0,-1e-3\n", 3, {"radius > 0", "-1e-3"}},
    {"negative temperature",
     "x,y,z,radius,temperature\n0,0,0,1,-1\n",
     2,
     {"'temperature'", "absolute temperature >= 0"}},
    {"no header line", "0.1,0.2,0.3,0.002\n", 1, {"holds numbers, not column names"}},
    {"Yade with attributes", "#format x_y_z_r_attrs\n0 0 0 1 5\n", 1, {"x_y_z_r_attrs"}},
    {"Yade row too long",
     "#format x_y_z_r\n0 0 0 1\n0 0 0 1 2\n",
     3,
     {"expected 4 fields", "got 5"}},
    {"semicolons", "x;y;z;radius\n", 1, {"unknown column(s) x;y;z;radius", "not semicolons"}},
    {"too few fields", "x,y,z,radius\n0,0,0\n", 2, {"expected 4 fields", "got 3"}},
    {"too many fields", "x,y,z,radius\n0,0,0,1,2\n", 2, {"expected 4 fields", "got 5"}},
    {"unknown columns",
     "x,y,z,radius,colour,mass\n0,0,0,1,2,3\n",
     1,
     {"unknown column(s) colour, mass"}},
    {"missing radius", "\nx,y,z\n0,0,0\n", 2, {"missing column 'radius'"}},
    {"duplicate column", "x,y,z,radius,x\n", 1, {"'x' and 'x'"}},
    {"partial velocity", "x,y,z,radius,vx,vy\n", 1, {"velocity", "all three"}},
    {"duplicate ids",
     "id,x,y,z,radius\n1,0,0,0,1\n2,0,0,0,1\n1,1,1,1,1\n",
     4,
     {"duplicate id 1", "first on line 2"}},
    {"negative id", "id,x,y,z,radius\n-1,0,0,0,1\n", 2, {"'id'", "integer id"}},
    {"header only", "x,y,z,radius\n", 1, {"no particles"}},
    {"truncated dump",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: ATOMS id x y z radius\n1 0 0 0 1\n"
     "2 1 1 1 1\n",
     4,
     {"declares 3 atoms but 2 rows", "truncated"}},
    {"huge declared count",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4000000000\nITEM: ATOMS id x y z radius\n"
     "1 0 0 0 1\n",
     4,
     {"declares 4000000000 atoms but 1 rows"}},
    {"count beyond 32 bits",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n99999999999\nITEM: ATOMS id x y z radius\n",
     4,
     {"number of atoms in [0, 4294967295]"}},
    {"dump cut before the atoms", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n", 3, {"truncated"}},
    {"bad timestep", "ITEM: TIMESTEP\nzero\n", 2, {"timestep", "'zero'"}},
    {"dump without radius",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z\n",
     5,
     {"missing column 'radius' (or 'diameter')"}},
    {"scaled coordinates",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id xs ys zs radius\n",
     5,
     {"scaled coordinates", "'xs'"}},
    {"dump row too short",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id x y z radius\n1 0 0 0 1\n"
     "2 0 0 1\n",
     7,
     {"expected 5 fields (id x y z radius), got 4"}},
    {"dump duplicate ids",
     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id x y z radius\n7 0 0 0 1\n"
     "7 0 0 3 1\n",
     7,
     {"duplicate id 7", "first on line 6"}},
    {"bad box", "ITEM: TIMESTEP\n0\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 one\n", 5, {"box bounds"}},
    {"stray line in a dump header", "ITEM: TIMESTEP\n0\nhello\n", 3, {"'hello'"}},
};

INSTANTIATE_TEST_SUITE_P(Table, BadParticleFile, testing::ValuesIn(bad_particle_files));

TEST(ParticleFile, FolderIsNotAParticleFile) {
    EXPECT_THROW(readParticleFile(data_dir), Error);
}

TEST(ParticleFile, MissingFileIsANamedError) {
    try {
        readParticleFile("/nonexistent/bed.csv");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/bed.csv"), std::string::npos);
    }
}

} // namespace
} // namespace tdem
