#include "tdem/io/LammpsData.hpp"

#include "TestFiles.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/workflow/Bed.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace tdem {
namespace {

// Three spheres out of id order, as LAMMPS' write_data writes them (atom style sphere), with a
// Masses section to skip and a Velocities section in yet another order.
constexpr const char* kLammpsDataBed =
    R"(LAMMPS data file via write_data, version 2 Aug 2023, timestep = 1000, units = si

3 atoms
1 atom types

-0.01 0.01 xlo xhi
-0.01 0.01 ylo yhi
0 0.02 zlo zhi

Masses

1 3.35e-5

Atoms # sphere

3 1 0.004 2500 0.0051 0 0.002
1 1 0.004 2500 -0.0051 0 0.002
2 1 0.0039 2480 0 1e-3 0.0021

Velocities

2 0.1 0.2 0.3 1.5 -2.5 3.5
3 0 0 -1e-3 0 0 0
1 -0.1 0 0 0 0 10
)";

TEST(LammpsData, ReadsAtomsAndVelocitiesExactly) {
    const ParticleFileContents read = parseParticleText(kLammpsDataBed, "bed.data");
    EXPECT_EQ(read.format, ParticleFileFormat::LammpsData);
    EXPECT_TRUE(read.has_id && read.has_velocity && read.has_angular_velocity);
    EXPECT_FALSE(read.has_temperature);
    const Particles& p = read.particles;
    ASSERT_EQ(p.size(), 3u);
    // The Atoms section's row order, as the other readers keep theirs.
    EXPECT_EQ(p.id, (std::vector<std::uint32_t>{3, 1, 2}));
    EXPECT_EQ(p.position[0], (Vec3{0.0051, 0.0, 0.002}));
    EXPECT_EQ(p.position[1], (Vec3{-0.0051, 0.0, 0.002}));
    EXPECT_EQ(p.position[2], (Vec3{0.0, 1e-3, 0.0021}));
    EXPECT_EQ(p.radius[0], 0.002);
    EXPECT_EQ(p.radius[2], 0.5 * 0.0039);
    EXPECT_EQ(p.velocity[0], (Vec3{0.0, 0.0, -1e-3}));
    EXPECT_EQ(p.velocity[1], (Vec3{-0.1, 0.0, 0.0}));
    EXPECT_EQ(p.velocity[2], (Vec3{0.1, 0.2, 0.3}));
    EXPECT_EQ(p.angular_velocity[1], (Vec3{0.0, 0.0, 10.0}));
    EXPECT_EQ(p.angular_velocity[2], (Vec3{1.5, -2.5, 3.5}));
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(p.material[i], 0);
        EXPECT_EQ(p.temperature[i], 0.0);
    }
    ASSERT_TRUE(read.box);
    EXPECT_EQ(read.box->lo, (Vec3{-0.01, -0.01, 0.0}));
    EXPECT_EQ(read.box->hi, (Vec3{0.01, 0.01, 0.02}));
    EXPECT_EQ(read.ignored_columns, (std::vector<std::string>{"atom-type", "density"}));
}

TEST(LammpsData, ReadsLiggghtsGranularWithImageFlags) {
    const ParticleFileContents read =
        parseParticleText("LIGGGHTS data file, atom_style granular\n"
                          "2 atoms\n"
                          "0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n"
                          "\nAtoms # granular\n\n"
                          "10 1 0.002 2500 0.25 0.5 0.0010 0 0 0\n"
                          "11 2 0.002 2500 0.75 0.5 0.0010 1 0 -1 # a comment\n",
                          "bed.data");
    const Particles& p = read.particles;
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p.id, (std::vector<std::uint32_t>{10, 11}));
    // Positions are read as given (inside the box); the image flags are ignored.
    EXPECT_EQ(p.position[1], (Vec3{0.75, 0.5, 0.0010}));
    EXPECT_EQ(p.radius[1], 0.001);
    EXPECT_EQ(p.velocity[1], (Vec3{}));
    EXPECT_FALSE(read.has_velocity);
    EXPECT_EQ(read.ignored_columns,
              (std::vector<std::string>{"atom-type", "density", "ix", "iy", "iz"}));
}

struct LammpsBadData {
    const char* what;
    const char* text;
    int line;
    std::vector<std::string> expected;
};

class LammpsBadDataFile : public testing::TestWithParam<LammpsBadData> {};

TEST_P(LammpsBadDataFile, NamesLineAndProblem) {
    const LammpsBadData& bad = GetParam();
    try {
        parseParticleText(bad.text, "bed.data");
        FAIL() << "no error for: " << bad.what;
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.context().line, bad.line) << message;
        const std::string where =
            bad.line > 0 ? "bed.data:" + std::to_string(bad.line) + ":" : "bed.data";
        EXPECT_NE(message.find(where), std::string::npos) << message;
        for (const std::string& part : bad.expected) {
            EXPECT_NE(message.find(part), std::string::npos)
                << "'" << part << "' missing from: " << message;
        }
    }
}

const LammpsBadData kLammpsBadDataFiles[] = {
    {"no Atoms section",
     "title\n\n1 atoms\n\nVelocities\n\n1 0 0 0 0 0 0\n",
     0,
     {"needs an 'Atoms' section", "sphere", "granular"}},
    {"too few columns",
     "title\n2 atoms\n\nAtoms # sphere\n\n1 1 0.002 2500 0 0 0\n2 1 0.002 2500 0.1 0\n",
     7,
     {"expected 7 fields", "image flags", "got 6"}},
    {"count mismatch",
     "title\n\n3 atoms\n\nAtoms\n\n1 1 0.002 2500 0 0 0\n2 1 0.002 2500 0.1 0 0\n",
     3,
     {"declares 3 atoms but the Atoms section (line 5) has 2 rows"}},
    {"unsupported style",
     "title\n1 atoms\nAtoms # atomic\n\n1 1 0 0 0\n",
     3,
     {"atom style 'atomic' is not supported", "sphere", "granular"}},
    {"hybrid style",
     "title\n1 atoms\nAtoms # hybrid sphere dipole\n\n1 1 0 0 0\n",
     3,
     {"atom style 'hybrid sphere dipole'"}},
    {"style in the title",
     "LIGGGHTS data file atom_style bond/gran\n1 atoms\nAtoms\n\n1 1 0.002 2500 0 0 0\n",
     1,
     {"atom style 'bond/gran'"}},
    {"not SI",
     "LAMMPS data file via write_data, timestep = 0, units = lj\n1 atoms\nAtoms\n\n"
     "1 1 1 1 0 0 0\n",
     1,
     {"units = lj", "SI"}},
    {"point particle",
     "title\n1 atoms\nAtoms\n\n1 1 0 2500 0 0 0\n",
     5,
     {"'diameter'", "column 3", "point particle"}},
    {"bad density",
     "title\n1 atoms\nAtoms\n\n1 1 0.002 -1 0 0 0\n",
     5,
     {"'density'", "density > 0"}},
    {"bad coordinate",
     "title\n1 atoms\nAtoms\n\n1 1 0.002 2500 0 nan 0\n",
     5,
     {"'y'", "finite number"}},
    {"duplicate id",
     "title\n2 atoms\nAtoms\n\n4 1 0.002 2500 0 0 0\n4 1 0.002 2500 1 0 0\n",
     6,
     {"duplicate atom id 4", "first on line 5"}},
    {"velocity of an unknown atom",
     "title\n1 atoms\nAtoms\n\n1 1 0.002 2500 0 0 0\n\nVelocities\n\n2 0 0 0 0 0 0\n",
     9,
     {"atom id 2 is not in the Atoms section"}},
    {"velocity row too short",
     "title\n1 atoms\nAtoms\n\n1 1 0.002 2500 0 0 0\n\nVelocities\n\n1 0 0 0\n",
     9,
     {"expected 7 fields (atom-ID vx vy vz wx wy wz)", "got 4"}},
    {"bad atom count", "title\n-2 atoms\nAtoms\n", 2, {"number of atoms"}},
    {"overlapping spheres",
     "title\n2 atoms\nAtoms\n\n1 1 0.002 2500 0 0 0\n2 1 0.002 2500 0 0 0.0001\n",
     6,
     {"overlap by"}},
};

INSTANTIATE_TEST_SUITE_P(Table, LammpsBadDataFile, testing::ValuesIn(kLammpsBadDataFiles));

TEST(LammpsData, DetectedFromTheHeader) {
    EXPECT_EQ(detectParticleFileFormat(kLammpsDataBed), ParticleFileFormat::LammpsData);
    EXPECT_EQ(detectParticleFileFormat("# bed\n\n 12  atoms # comment\n"),
              ParticleFileFormat::LammpsData);
    // A section before the count, or a CSV, is not a data file.
    EXPECT_EQ(detectParticleFileFormat("title\nAtoms\n\n3 atoms\n"), ParticleFileFormat::Csv);
    EXPECT_EQ(detectParticleFileFormat("x,y,z,radius\n0,0,0,1\n"), ParticleFileFormat::Csv);
    EXPECT_TRUE(looksLikeLammpsData(kLammpsDataBed));
}

TEST(LammpsData, ReadWhereABedIsRead) {
    const test::TempDir dir("lammps-data");
    const std::filesystem::path file = dir / "bed.data";
    std::ofstream(file) << kLammpsDataBed;
    CaseConfig config;
    config.particles.file = file;
    const Bed bed = makeBed(config);
    ASSERT_EQ(bed.particles.size(), 3u);
    EXPECT_EQ(bed.particles.id[0], 3u);
    EXPECT_EQ(bed.particles.velocity[2], (Vec3{0.1, 0.2, 0.3}));
}

TEST(LammpsData, AFileOfNoFormatNamesThemAll) {
    // The trap: a data file whose count line is broken was read as CSV and told only of columns.
    const std::string broken = "LAMMPS data file\n\n3 atomz\n\nAtoms\n\n1 1 0.002 2500 0 0 0\n";
    for (const std::string& text : {broken, std::string("hello world\n1 2 3\n")}) {
        try {
            parseParticleText(text, "bed.txt");
            FAIL() << "no error for: " << text;
        } catch (const Error& e) {
            const std::string message = e.what();
            for (const char* part :
                 {"unknown column(s)", "CSV", "dump", "'ITEM: TIMESTEP'", "data file", "'N atoms'",
                  "'Atoms' section", "Yade", "'#format x_y_z_r'"}) {
                EXPECT_NE(message.find(part), std::string::npos)
                    << "'" << part << "' missing from: " << message;
            }
        }
    }
}

} // namespace
} // namespace tdem
