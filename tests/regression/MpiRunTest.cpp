// `mpirun -np N tdem run`: the real binary under Open MPI at 1 to 4 ranks against the serial run
// of the same case (a settled 800-sphere bed from tests/data, settled again for 836 steps, then
// compressed to two target pressures, ~2300 steps in all); kill -9 of an mpirun mid-compression
// and --resume on another rank count, MPI -> serial included; the same case with coupled heat
// (temperatures and heat books, a kill and resume too); the heat stage alone, its ParaView frames
// too; ParaView frames in pieces read back with VTK; bad input and a blow-up on one rank under MPI
// end every rank with one message.
//
// The bounds (docs/reliability.md, "Determinism under MPI"): one rank is the serial run bit for
// bit. On more ranks a particle near a cut plane adds its pair forces in another order (local
// neighbours, then ghosts), a difference of an ulp that the bed's contacts amplify step after
// step (about tenfold every 500 steps here). Measured on this case at 2, 3 and 4 ranks:
// positions at most 1.8e-16 m apart after the settle, 2.7e-14 m at the first target and
// 1.7e-13 m at the second; plate forces 5e-10 of the force. The bounds, 1e-11 m (5e-9 of a
// radius) and 1e-7 of the force, leave a factor 60 and 200 over that for other machines' and
// resumes' orders, while a real fault (a pair lost, a ghost a step late, a wall force summed
// wrong) moves a sphere by more than that within one step. The steps themselves are the same on
// every rank count: the plate curve's rows come at the same times, bit for bit.
//
// Under mpirun the sums are identity-ordered by default (SumOrder::identity): every rank count
// and a serial run of the case with `sum_order = "identity"` write the same files, byte for
// byte, and a run killed on 2 ranks and resumed on 2 or 3 writes the uninterrupted run's.

#include "../unit/io/TestFiles.hpp"
#include "HeatFrameCheck.hpp"
#include "MpiCommand.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/Checkpoint.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/Json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

constexpr double kMpiPositionBound = 1e-11;   // [m]
constexpr double kMpiForceBound = 1e-7;       // of the plate force, and of a wall's heat flow
constexpr double kMpiTemperatureBound = 1e-8; // [K], coupled heat
constexpr double kMpiHeatBound = 1e-9;        // [J], coupled heat's stored heat and heat in

constexpr const char* kMpiCase = R"([material]
youngs_modulus = 5.0e8
[container]
radius = 0.015
height = 0.2
[particles]
file = "bed.csv"
[settle]
max_time = 0.004
min_time = 0.004
kinetic_energy_per_particle = 1.0e-30
check_interval = 0.001
[compress]
plate_speed = 0.4
approach_speed = 0.4
start_gap = 0.0005
target_pressures = [0.3e4, 1e4]
record_interval = 5e-5
[output]
dir = "out"
checkpoint_interval = 1000
checkpoint_steps = 400
)";

using tdem::test::readText;
using tdem::test::tdemOnRanks;

/// A scratch folder with the case and its bed, and the case with the identity-ordered sums
/// (docs/reliability.md, "Determinism under MPI"), which a serial run takes only when asked.
class MpiRunFolder {
public:
    explicit MpiRunFolder(const std::string& name, const std::string& case_text = kMpiCase)
        : m_dir("mpirun-" + name) {
        tdem::test::writeText(m_dir / "case.toml", case_text);
        tdem::test::writeText(m_dir / "case-identity.toml",
                              "[simulation]\nsum_order = \"identity\"\n" + case_text);
        fs::copy_file(fs::path(TDEM_TEST_DATA_DIR) / "settled-bed-800.csv", m_dir / "bed.csv");
    }
    const fs::path& path() const noexcept { return m_dir.path(); }

private:
    tdem::test::TempDir m_dir;
};

/// The command line that runs `case_file` into `out` on `ranks` ranks (0: plain tdem, no
/// mpirun).
std::string tdemCommand(int ranks, const std::string& out, const std::string& extra = "",
                        const std::string& case_file = "case.toml") {
    return tdemOnRanks(ranks, "run " + case_file + " -o " + out + " -q -j 1 --no-plots" + extra);
}

/// The log of a run into `out`: log-`out`.txt, a '/' made '_'.
std::string logName(std::string out) {
    std::replace(out.begin(), out.end(), '/', '_');
    return "log-" + out + ".txt";
}

/// Runs tdemCommand() in `dir`, its output appended to `dir`/logName(out); the exit status.
int runIn(const fs::path& dir, int ranks, const std::string& out, const std::string& extra = "",
          const std::string& case_file = "case.toml") {
    const std::string command = "cd '" + dir.string() + "' && " +
                                tdemCommand(ranks, out, extra, case_file) + " >> " + logName(out) +
                                " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

/// Expects `file` of run `b` to equal run `a`'s: the same rows, ids, radii and times bit for bit,
/// the positions within kMpiPositionBound, the plate force and the wall heat flows within
/// kMpiForceBound of them, temperatures within kMpiTemperatureBound, stored heat and heat in
/// within kMpiHeatBound.
void expectSameWithinBounds(const fs::path& a, const fs::path& b, const std::string& file) {
    SCOPED_TRACE(file);
    const tdem::CsvTable left = tdem::readCsvTable(a / file);
    const tdem::CsvTable right = tdem::readCsvTable(b / file);
    ASSERT_EQ(left.rows(), right.rows());
    ASSERT_EQ(left.columns(), right.columns());
    for (std::size_t c = 0; c < left.columns().size(); ++c) {
        const std::string& name = left.columns()[c];
        for (std::size_t r = 0; r < left.rows(); ++r) {
            const double x = left.at(r, c);
            const double y = right.at(r, c);
            if (name == "id" || name == "radius" || name == "time") {
                ASSERT_EQ(x, y) << name << " row " << r;
            } else if (name == "x" || name == "y" || name == "z" || name == "plate_z") {
                ASSERT_NEAR(x, y, kMpiPositionBound) << name << " row " << r;
            } else if (name == "force" || name.starts_with("heat_flow")) {
                ASSERT_NEAR(x, y, kMpiForceBound * std::abs(x)) << name << " row " << r;
            } else if (name == "temperature") {
                ASSERT_NEAR(x, y, kMpiTemperatureBound) << name << " row " << r;
            } else if (name == "stored_heat" || name == "wall_heat_in") {
                ASSERT_NEAR(x, y, kMpiHeatBound) << name << " row " << r;
            }
        }
    }
}

const char* const kMpiCompared[] = {"compress/plate.csv", "settle/state.csv",
                                    "compress/p0.03/state.csv", "compress/p0.1/state.csv"};

void expectMatchesTheSerialRun(const fs::path& dir, const std::string& serial,
                               const std::string& other) {
    for (const char* file : kMpiCompared) {
        expectSameWithinBounds(dir / serial, dir / other, file);
    }
}

/// Expects each of `files` of run "mpi" in `dir` to be run "serial"'s, byte for byte.
void expectTheSerialBytes(const fs::path& dir, std::initializer_list<const char*> files) {
    for (const char* file : files) {
        EXPECT_EQ(readText(dir / "mpi" / file), readText(dir / "serial" / file)) << file;
    }
}

/// Expects run `b`'s compared files to be run `a`'s, byte for byte.
void expectSameBytes(const fs::path& dir, const std::string& a, const std::string& b) {
    for (const char* file : kMpiCompared) {
        EXPECT_EQ(readText(dir / b / file), readText(dir / a / file))
            << a << " and " << b << ": " << file;
    }
}

bool mpiAvailable() {
#ifdef TDEM_MPIEXEC
    return true;
#else
    return false;
#endif
}

class MpiRun : public ::testing::TestWithParam<int> {};

TEST_P(MpiRun, PlateCurveAndBedsMatchTheSerialRun) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const int ranks = GetParam();
    const MpiRunFolder folder("ranks" + std::to_string(ranks));
    ASSERT_EQ(runIn(folder.path(), 0, "serial"), 0) << readText(folder.path() / "log-serial.txt");
    ASSERT_EQ(runIn(folder.path(), ranks, "mpi"), 0) << readText(folder.path() / "log-mpi.txt");
    if (ranks == 1) {
        // One rank takes the serial path: the same files, byte for byte.
        expectSameBytes(folder.path(), "serial", "mpi");
        return;
    }
    expectMatchesTheSerialRun(folder.path(), "serial", "mpi");
    // Under mpirun the sums are identity-ordered by default: the files of a serial run that asks
    // for that order, byte for byte, on every rank count.
    ASSERT_EQ(runIn(folder.path(), 0, "serial-identity", "", "case-identity.toml"), 0)
        << readText(folder.path() / "log-serial-identity.txt");
    expectSameBytes(folder.path(), "serial-identity", "mpi");
    // The summaries have the serial run's form: the same keys, the whole bed's counts.
    const std::string summary = readText(folder.path() / "mpi" / "summary.json");
    EXPECT_NE(summary.find("\"particles\": 800"), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"ranks\": " + std::to_string(ranks)), std::string::npos) << summary;
}

INSTANTIATE_TEST_SUITE_P(Ranks, MpiRun, ::testing::Values(1, 2, 3, 4));

// The heat stage on its own, from a bed the serial run of kMpiCase compressed to 10 kPa
// (tests/data/pressed-bed-800.csv, with the plate where that run left it): every rank count
// heats the very same bed, so the only difference left is the solver's. The steady solve
// (hypre's BoomerAMG-PCG to a relative residual of 1e-14 against Eigen's LDLT) gives the serial
// kappa_eff to 1e-10; backward-Euler steps give the serial profiles to 1e-10 of the wall
// difference (docs/reliability.md, "Heat under MPI").
const std::string kMpiHeatCase = tdem::test::pressedBedHeatCase();

class MpiHeatRun : public ::testing::TestWithParam<int> {};

TEST_P(MpiHeatRun, HeatStageGivesTheSerialKappaAndProfiles) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const int ranks = GetParam();
    // ParaView frames too: gathered on rank 0 on 2 ranks, in pieces on 3.
    const MpiRunFolder folder("heat" + std::to_string(ranks),
                              kMpiHeatCase + "vtk = true\n" +
                                  (ranks == 3 ? "vtk_pieces = true\n" : ""));
    fs::copy_file(fs::path(TDEM_TEST_DATA_DIR) / "pressed-bed-800.csv", folder.path() / "bed.csv",
                  fs::copy_options::overwrite_existing);
    ASSERT_EQ(runIn(folder.path(), 0, "serial"), 0) << readText(folder.path() / "log-serial.txt");
    ASSERT_EQ(runIn(folder.path(), ranks, "mpi"), 0) << readText(folder.path() / "log-mpi.txt");
    const auto kappa = [&](const std::string& out) {
        const std::string summary = readText(folder.path() / out / "heat/summary.json");
        const std::size_t at = summary.find("\"kappa_eff\": ");
        EXPECT_NE(at, std::string::npos) << summary;
        return std::stod(summary.substr(at + 13));
    };
    const double serial_kappa = kappa("serial");
    EXPECT_GT(serial_kappa, 0.0);
    EXPECT_NEAR(kappa("mpi"), serial_kappa, 1e-10 * serial_kappa);
    const tdem::CsvTable serial = tdem::readCsvTable(folder.path() / "serial/heat/profile.csv");
    const tdem::CsvTable mpi = tdem::readCsvTable(folder.path() / "mpi/heat/profile.csv");
    ASSERT_EQ(serial.rows(), mpi.rows());
    ASSERT_GT(serial.rows(), 0U);
    const double wall_difference = 100.0; // the default walls, 500 K and 400 K
    for (std::size_t r = 0; r < serial.rows(); ++r) {
        EXPECT_EQ(serial.at(r, 1), mpi.at(r, 1)) << "bin height, row " << r;
        EXPECT_NEAR(serial.at(r, 2), mpi.at(r, 2), 1e-10 * wall_difference) << "row " << r;
    }
    // Frames at t = 0, the profile times and the end; 300 K, the default initial temperature.
    for (const char* out : {"serial", "mpi"}) {
        tdem::test::expectHeatFrames(folder.path() / out / "heat", {0.0, 5.0, 20.0}, 300.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Ranks, MpiHeatRun, ::testing::Values(2, 3));

// Coupled heat (heat.coupled = true, the explicit step inside the DEM's contact pass, in air) on
// kMpiCase, the bed starting at 300 K between the floor at 500 K and the plate at 400 K: the
// temperatures, the heat books (heat.csv) and the summary. One rank is the serial run byte for
// byte. At 2 and 3 ranks the differences come from the same reordered force sums as the
// positions' (a pair's conductance follows its overlap), plus the heat sums' own order.
// Measured at 2, 3 and 4 ranks (docs/reliability.md, "Determinism under MPI"): temperatures at
// most 1.5e-10 K apart, the wall heat flows 7e-10 of the flow (the plate's, as its force), the
// stored heat and the heat in 1.5e-11 J (of ~3 J moved). The bounds, 1e-8 K, 1e-7 of the flow and
// 1e-9 J, leave a factor 65 over that, while a ghost's temperature a step late or a wall's flow
// counted twice is off by kelvins and watts. The coupled case writes no kappa_eff or tau: those
// come from the static heat stage (MpiHeatRun), which a coupled case replaces.
constexpr const char* kMpiCoupledHeat = R"([heat]
coupled = true
solver = "explicit"
every_n_steps = 1
)";

/// The coupled heat case: kMpiCase in air with kMpiCoupledHeat.
std::string coupledHeatCase() {
    return std::string("gas = \"air\"\n") + kMpiCase + kMpiCoupledHeat;
}

/// Gives `folder`'s bed a temperature column of 300 K (a particle file's spheres start at it).
void startBedAt300Kelvin(const MpiRunFolder& folder) {
    std::istringstream settled(readText(folder.path() / "bed.csv"));
    std::ofstream bed(folder.path() / "bed.csv");
    std::string line;
    std::getline(settled, line);
    bed << line << ",temperature\n";
    while (std::getline(settled, line)) {
        bed << line << ",300\n";
    }
}

double summaryNumber(const fs::path& file, const std::string& key) {
    return tdem::readJsonFile(file).number(key);
}

/// The heat stored since the start equals the heat in through the walls, to round-off: each heat
/// step rounds each sphere's T += dt q / C by at most half an ulp of T (2^-45 K below 512 K),
/// C ulp / 2 of heat, and the two sums of C_i T_i round by at most n eps of the heat stored.
void expectCoupledBooksClose(const fs::path& run) {
    const double moved = summaryNumber(run / "heat/summary.json", "stored_heat_change");
    const double heat_in = summaryNumber(run / "heat/summary.json", "wall_heat_in");
    const double steps = summaryNumber(run / "heat/summary.json", "heat_steps");
    const double stored = tdem::readCsvTable(run / "heat/heat.csv").at(0, 1);
    const double spheres = 800.0;
    const double capacity = 2500.0 * 4.0 / 3.0 * 3.14159265358979 * 8e-9 * 900.0; // R = 2 mm
    const double bound = steps * spheres * capacity * std::ldexp(1.0, -45) +
                         2.0 * spheres * std::numeric_limits<double>::epsilon() * stored;
    EXPECT_GT(moved, 1.0);
    EXPECT_NEAR(moved, heat_in, bound) << run;
}

/// Run `other`'s heat books and heat summary against run `serial`'s, within the bounds.
void expectTheSerialHeatBooks(const fs::path& dir, const std::string& serial,
                              const std::string& other) {
    expectSameWithinBounds(dir / serial, dir / other, "heat/heat.csv");
    const fs::path a = dir / serial / "heat/summary.json";
    const fs::path b = dir / other / "heat/summary.json";
    EXPECT_EQ(summaryNumber(a, "heat_steps"), summaryNumber(b, "heat_steps"));
    for (const char* key : {"stored_heat_change", "wall_heat_in"}) {
        EXPECT_NEAR(summaryNumber(a, key), summaryNumber(b, key), kMpiHeatBound) << key;
    }
    for (const char* key : {"heat_flow_bottom", "heat_flow_top"}) {
        const double flow = summaryNumber(a, key);
        EXPECT_NEAR(flow, summaryNumber(b, key), kMpiForceBound * std::abs(flow)) << key;
    }
    expectCoupledBooksClose(dir / serial);
    expectCoupledBooksClose(dir / other);
}

class MpiCoupledRun : public ::testing::TestWithParam<int> {};

TEST_P(MpiCoupledRun, TemperaturesAndHeatBooksMatchTheSerialRun) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const int ranks = GetParam();
    const MpiRunFolder folder("coupled" + std::to_string(ranks), coupledHeatCase());
    startBedAt300Kelvin(folder);
    ASSERT_EQ(runIn(folder.path(), 0, "serial"), 0) << readText(folder.path() / "log-serial.txt");
    ASSERT_EQ(runIn(folder.path(), ranks, "mpi"), 0) << readText(folder.path() / "log-mpi.txt");
    if (ranks == 1) {
        expectTheSerialBytes(folder.path(),
                             {kMpiCompared[0], kMpiCompared[1], kMpiCompared[2], kMpiCompared[3],
                              "heat/heat.csv", "heat/summary.json"});
        expectCoupledBooksClose(folder.path() / "mpi");
        return;
    }
    expectMatchesTheSerialRun(folder.path(), "serial", "mpi");
    expectTheSerialHeatBooks(folder.path(), "serial", "mpi");
}

INSTANTIATE_TEST_SUITE_P(Ranks, MpiCoupledRun, ::testing::Values(1, 2, 3));

// Settle's stop test under mpirun: the 800-sphere bed settled again with a threshold it reaches
// at its first check (1 ms, 209 steps). Each particle's kinetic energy goes with its id to rank 0
// and the id-ordered mean to every rank, so the stage ends at the serial run's step; the mean
// agrees within 1e-9 of the serial one (the beds differ by 1.8e-16 m after a whole settle here,
// ~1e-16 relative in the velocities). The bed gathered whole on every rank once had no densities,
// its energy was NaN, and the stage ran to its maximum time.
/// kMpiCase's settle, ending by a threshold from 1 ms on, with no compression.
std::string settleCase() {
    std::string text = std::string(kMpiCase).substr(0, std::string(kMpiCase).find("[compress]"));
    const auto set = [&](const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
    };
    set("min_time = 0.004", "min_time = 0.001");
    set("kinetic_energy_per_particle = 1.0e-30", "kinetic_energy_per_particle = 1.0e-3");
    return text + "[output]\ndir = \"out\"\n";
}

TEST(MpiSettle, TheKineticEnergyTestEndsTheStageAtTheSerialStep) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const MpiRunFolder folder("settle", settleCase());
    ASSERT_EQ(runIn(folder.path(), 0, "serial"), 0) << readText(folder.path() / "log-serial.txt");
    ASSERT_EQ(runIn(folder.path(), 2, "mpi"), 0) << readText(folder.path() / "log-mpi.txt");
    const auto value = [&](const std::string& out, const std::string& key) {
        const std::string summary = readText(folder.path() / out / "settle/summary.json");
        const std::size_t at = summary.find("\"" + key + "\": ");
        EXPECT_NE(at, std::string::npos) << summary;
        return summary.substr(at + key.size() + 4, summary.find('\n', at) - at - key.size() - 4);
    };
    EXPECT_EQ(value("mpi", "ended_by"), "\"kinetic energy below threshold\",");
    EXPECT_EQ(value("mpi", "steps"), value("serial", "steps"));
    const double serial_energy = std::stod(value("serial", "kinetic_energy_per_particle"));
    EXPECT_GT(serial_energy, 0.0);
    EXPECT_NEAR(std::stod(value("mpi", "kinetic_energy_per_particle")), serial_energy,
                1e-9 * serial_energy);
}

// ParaView frames in pieces (output.vtk_pieces = true): kMpiCase's settle for 1 ms, a frame every
// 0.5 ms, on 2 ranks and serially, read with VTK's own parallel reader
// (vtkXMLPPolyDataReader, Debian's python3-vtk9): every frame the .pvd lists is a .pvtp of one
// piece per rank holding the 800 spheres once, with the .pvd's TIME, and the last frame holds the
// positions, radii and temperatures of the stage's state.csv exactly (both written from the same
// state, 17 digits). Skipped, saying so, where vtk is not importable. (tests/mpi/VtkPiecesTest.cpp
// checks pieces against a one-file frame text for text.)
std::string framesCase() {
    const std::string text = kMpiCase;
    return text.substr(0, text.find("[settle]")) +
           "[settle]\nmax_time = 0.001\nmin_time = 0.001\nkinetic_energy_per_particle = 1e-30\n"
           "check_interval = 0.0005\n[output]\ndir = \"out\"\nvtk = true\nvtk_pieces = true\n"
           "vtk_interval = 0.0005\n";
}

constexpr const char* kFramesScript = R"(
import csv, os, sys, xml.etree.ElementTree as ET
try:
    from vtkmodules.vtkIOXML import vtkXMLPPolyDataReader
except ImportError as error:
    print("NO-VTK", error)
    sys.exit(0)
stage = sys.argv[1]
entries = list(ET.parse(os.path.join(stage, "frames.pvd")).getroot().find("Collection"))
assert len(entries) >= 2, len(entries)
for entry in entries:
    assert entry.get("file").endswith(".pvtp"), entry.get("file")
    reader = vtkXMLPPolyDataReader()
    reader.SetFileName(os.path.join(stage, entry.get("file")))
    reader.Update()
    data = reader.GetOutput()
    assert data.GetNumberOfPoints() == 800 and data.GetNumberOfVerts() == 800, entry.get("file")
    assert data.GetFieldData().GetArray("TIME").GetValue(0) == float(entry.get("timestep"))
    ids = data.GetPointData().GetArray("id")
    assert sorted(ids.GetValue(i) for i in range(800)) == list(range(800))
state = {int(row["id"]): row for row in csv.DictReader(open(os.path.join(stage, "state.csv")))}
arrays = data.GetPointData()
for i in range(800):
    row = state[int(ids.GetValue(i))]
    assert list(data.GetPoint(i)) == [float(row[c]) for c in ("x", "y", "z")], row["id"]
    assert arrays.GetArray("radius").GetValue(i) == float(row["radius"])
    assert arrays.GetArray("temperature").GetValue(i) == float(row["temperature"])
print("frames", len(entries), "pieces", reader.GetNumberOfPieces())
)";

/// Runs framesCase() on `ranks` ranks (0: plain tdem) and reads its frames with VTK; expects
/// `pieces` per frame.
void expectFramesInPieces(int ranks, int pieces) {
    if (!tdem::test::havePython()) {
        GTEST_SKIP() << "/usr/bin/python3 not found";
    }
    const MpiRunFolder folder("frames" + std::to_string(ranks), framesCase());
    ASSERT_EQ(runIn(folder.path(), ranks, "out"), 0) << readText(folder.path() / "log-out.txt");
    const auto output =
        tdem::test::runPython(folder.path(), kFramesScript, folder.path() / "out" / "settle");
    ASSERT_TRUE(output) << "the VTK script failed";
    if (output->rfind("NO-VTK", 0) == 0) {
        GTEST_SKIP() << "VTK's Python module is not importable by /usr/bin/python3: " << *output;
    }
    EXPECT_EQ(output->rfind("frames ", 0), 0U) << *output;
    EXPECT_NE(output->find(" pieces " + std::to_string(pieces) + "\n"), std::string::npos)
        << *output;
}

TEST(MpiFrames, ASerialRunWritesOnePieceAndItsIndex) {
    expectFramesInPieces(0, 1);
}

TEST(MpiFrames, TwoRanksWriteAPieceEachAndVtkJoinsThemIntoTheBed) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    expectFramesInPieces(2, 2);
}

// `tdem reproduce` under mpirun: the study of kMpiCase with a short implicit heating (both of
// the paper's thermal cases on both saved beds), on 2 ranks against the serial study. The beds
// differ by the DEM's bounds above (positions within 1.7e-13 m, overlaps ~1e-6 m, so contact
// radii within ~1e-7 relative); the heat solves add 1e-10 (MpiHeatRun). Every number of
// study.csv agrees to 1e-6 of its value, ten times that; a bed lost or heated twice, or a
// rank's share missing from a total, moves them by percents.
constexpr const char* kMpiStudyHeat = R"([heat]
solver = "implicit"
duration = 20.0
dt = 0.5
profile_times = [5.0, 20.0]
)";

TEST(MpiReproduce, TheStudyOnTwoRanksGivesTheSerialStudyTable) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const MpiRunFolder folder("reproduce", std::string(kMpiCase) + kMpiStudyHeat);
    const auto study = [&](int ranks, const std::string& out) {
        const std::string command =
            "cd '" + folder.path().string() + "' && " +
            tdemOnRanks(ranks, "reproduce --case case.toml -o " + out + " -q -j 1 --no-plots") +
            " >> " + logName(out) + " 2>&1";
        return std::system(command.c_str());
    };
    ASSERT_EQ(study(0, "serial"), 0) << readText(folder.path() / "log-serial.txt");
    ASSERT_EQ(study(2, "mpi"), 0) << readText(folder.path() / "log-mpi.txt");
    const tdem::CsvTable serial = tdem::readCsvTable(folder.path() / "serial/study.csv");
    const tdem::CsvTable mpi = tdem::readCsvTable(folder.path() / "mpi/study.csv");
    ASSERT_EQ(serial.rows(), 2U);
    ASSERT_EQ(mpi.rows(), serial.rows());
    ASSERT_EQ(mpi.columns(), serial.columns());
    for (std::size_t c = 0; c < serial.columns().size(); ++c) {
        for (std::size_t r = 0; r < serial.rows(); ++r) {
            const double x = serial.at(r, c);
            const double y = mpi.at(r, c);
            if (std::isnan(x)) {
                EXPECT_TRUE(std::isnan(y)) << serial.columns()[c] << " row " << r;
                continue;
            }
            EXPECT_NEAR(y, x, 1e-6 * std::abs(x)) << serial.columns()[c] << " row " << r;
        }
    }
    EXPECT_GT(serial.at(0, 5), 0.0); // kappa_eff: the beds conduct
    for (const char* file :
         {"report.md", "heat-case-b/p0.1/summary.json", "heat/p0.03/state.csv"}) {
        EXPECT_TRUE(fs::exists(folder.path() / "mpi" / file)) << file;
    }
}

/// Whether `dir`/`out`/checkpoints holds a whole checkpoint written inside the compress stage
/// after `saved_beds` beds were saved (the names are given by an atomic rename; one pruned while
/// read is skipped).
bool midCompressCheckpoint(const fs::path& dir, const std::string& out, double saved_beds) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir / out / "checkpoints", error)) {
        if (entry.path().extension() != ".tdemckpt") {
            continue;
        }
        try {
            const tdem::CheckpointHeader header = tdem::readCheckpointHeader(entry.path());
            if (header.stage == "compress" && !header.progressValue("done") &&
                header.progressValue("targets_reached").value_or(0.0) >= saved_beds) {
                return true;
            }
        } catch (const tdem::Error&) {
            // pruned while being read
        }
    }
    return false;
}

/// Kills `pid` and every process it started (the ranks: Open MPI gives each its own process
/// group, so a group kill would miss them) with SIGKILL, as a batch system ends a job.
void killTree(pid_t pid) {
    for (const auto& entry : fs::directory_iterator("/proc")) {
        const std::string stat = readText(entry.path() / "stat");
        const std::size_t close = stat.rfind(')');
        if (close == std::string::npos) {
            continue;
        }
        std::istringstream fields(stat.substr(close + 2));
        char state = 0;
        pid_t parent = 0;
        fields >> state >> parent;
        if (parent == pid) {
            killTree(std::stoi(entry.path().filename().string()));
        }
    }
    kill(pid, SIGKILL);
}

/// Starts the case on `ranks` ranks (0: no mpirun) into `out` and kill -9s it, mpirun and ranks,
/// once a checkpoint inside the compress stage after `saved_beds` saved beds exists. False if the
/// run ended first.
bool runAndKillMidCompression(const fs::path& dir, int ranks, const std::string& out,
                              double saved_beds) {
    const pid_t child = fork();
    if (child == 0) {
        if (chdir(dir.c_str()) != 0) {
            _exit(127);
        }
        const std::string command = "exec " + tdemCommand(ranks, out) + " > log-killed.txt 2>&1";
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    for (;;) {
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) {
            return false;
        }
        if (midCompressCheckpoint(dir, out, saved_beds)) {
            killTree(child);
            waitpid(child, &status, 0);
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

/// The heat a resume test's case has: none, coupled (coupledHeatCase), or a static heat stage
/// after the compression (staticHeatCase).
enum class ResumedHeat { none, coupled, static_stage };

/// kMpiCase in air with a short explicit static heat stage: each saved bed is heated.
std::string staticHeatCase() {
    return std::string("gas = \"air\"\n") + kMpiCase + R"([heat]
solver = "explicit"
duration = 10.0
dt = 0.2
bins = 6
probe_interval = 2.0
profile_times = [5.0, 10.0]
)";
}

/// The static heat stage's files of both saved beds, all but the summaries (their wall times).
const char* const kStaticHeatFiles[] = {"heat/p0.03/state.csv",  "heat/p0.03/profile.csv",
                                        "heat/p0.03/heat.csv",   "heat/p0.1/state.csv",
                                        "heat/p0.1/profile.csv", "heat/p0.1/heat.csv"};

/// Kill -9 on `killed_ranks` mid-compression, --resume on `resumed_ranks` (0: serial): the run
/// continues inside the stage and ends as the serial run does, within the bounds; between
/// distributed runs (identity-ordered sums) it ends as the uninterrupted run does, bit for bit.
/// `heat`: coupled, its heat books compared too; static, the kill after the first saved bed, so
/// that the resumed run reads that bed back from its file (under MPI each rank its share) and
/// heats it with the one it saves next, the heat stage's files compared too.
void expectResumeOnAnotherRankCount(int killed_ranks, int resumed_ranks,
                                    ResumedHeat heat = ResumedHeat::none) {
    const bool coupled = heat == ResumedHeat::coupled;
    const bool static_heat = heat == ResumedHeat::static_stage;
    const std::string name = std::string(coupled       ? "coupled"
                                         : static_heat ? "heated"
                                                       : "") +
                             "resume" + std::to_string(killed_ranks) + "to" +
                             std::to_string(resumed_ranks);
    const MpiRunFolder folder(name, coupled       ? coupledHeatCase()
                                    : static_heat ? staticHeatCase()
                                                  : std::string(kMpiCase));
    if (coupled) {
        startBedAt300Kelvin(folder);
    }
    const fs::path& dir = folder.path();
    ASSERT_EQ(runIn(dir, 0, "serial"), 0) << readText(dir / "log-serial.txt");
    ASSERT_TRUE(runAndKillMidCompression(dir, killed_ranks, "run", static_heat ? 1.0 : 0.0))
        << "the run ended before a checkpoint in the compress stage";
    ASSERT_EQ(runIn(dir, resumed_ranks, "run", " --resume"), 0) << readText(dir / "log-run.txt");
    EXPECT_NE(readText(dir / "log-run.txt").find("(stage compress unfinished"), std::string::npos)
        << readText(dir / "log-run.txt");
    expectMatchesTheSerialRun(dir, "serial", "run");
    if (coupled) {
        expectTheSerialHeatBooks(dir, "serial", "run");
    }
    if (killed_ranks > 1 && resumed_ranks > 1) {
        ASSERT_EQ(runIn(dir, killed_ranks, "whole"), 0) << readText(dir / "log-whole.txt");
        expectSameBytes(dir, "whole", "run");
        for (const char* file : kStaticHeatFiles) {
            if (static_heat) {
                const std::string whole = readText(dir / "whole" / file);
                EXPECT_FALSE(whole.empty()) << file;
                EXPECT_EQ(readText(dir / "run" / file), whole) << file;
            }
        }
    }
}

// With a static heat stage after the compression, killed after the first saved bed: the
// compression and the heat stage's files are the uninterrupted run's, bit for bit.
TEST(MpiResume, KilledOnTwoRanksResumesOnTwoBitForBit) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    expectResumeOnAnotherRankCount(2, 2, ResumedHeat::static_stage);
}

TEST(MpiResume, KilledOnTwoRanksResumesOnThree) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    expectResumeOnAnotherRankCount(2, 3);
}

TEST(MpiResume, KilledOnThreeRanksResumesWithoutMpi) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    expectResumeOnAnotherRankCount(3, 0);
}

// Coupled heat: the temperatures and the heat books travel in the serial checkpoint format.
TEST(MpiResume, CoupledHeatKilledOnTwoRanksResumesOnThree) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    expectResumeOnAnotherRankCount(2, 3, ResumedHeat::coupled);
}

TEST(MpiResume, KilledWithoutMpiResumesOnTwoRanks) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    expectResumeOnAnotherRankCount(0, 2);
}

/// How many lines of `text` contain `what`.
std::size_t linesWith(const std::string& text, const std::string& what) {
    std::size_t count = 0;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        count += line.find(what) != std::string::npos ? 1 : 0;
    }
    return count;
}

/// No temporary file of an atomic write left anywhere under `dir`.
void expectNothingHalfWritten(const fs::path& dir) {
    if (!fs::exists(dir)) {
        return;
    }
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
            << entry.path();
    }
}

TEST(MpiBadInput, AnErrorEveryRankFindsIsPrintedOnceAndEndsEveryRank) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    std::string bad = kMpiCase;
    bad.replace(bad.find("plate_speed"), 11, "plate_sped");
    const MpiRunFolder folder("badkey", bad);
    EXPECT_NE(runIn(folder.path(), 3, "out"), 0);
    const std::string log = readText(folder.path() / "log-out.txt");
    EXPECT_EQ(linesWith(log, "tdem: error:"), 1U) << log;
    EXPECT_NE(log.find("plate_sped"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(folder.path() / "out")) << "nothing is written before the run";
}

// Coupled heat runs distributed with the explicit solver (inside the contact pass) only.
TEST(MpiBadInput, ImplicitCoupledHeatIsRefusedBeforeAnythingIsWritten) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const MpiRunFolder folder("heat", std::string(kMpiCase) +
                                          "[heat]\ncoupled = true\nsolver = \"implicit\"\n");
    EXPECT_NE(runIn(folder.path(), 2, "out"), 0);
    const std::string log = readText(folder.path() / "log-out.txt");
    EXPECT_EQ(linesWith(log, "tdem: error:"), 1U) << log;
    EXPECT_NE(log.find("heat.solver = \"explicit\""), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(folder.path() / "out"));
}

// One sphere of the bed shot sideways at 1e5 m/s: at the first safe point the rank that owns it
// finds it outside the container, the others find nothing; every rank stops there, and the one
// message names the cause.
TEST(MpiBadInput, ABlowUpOnOneRankEndsEveryRankWithOneMessage) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const MpiRunFolder folder("blowup");
    {
        std::istringstream settled(readText(folder.path() / "bed.csv"));
        std::ofstream bed(folder.path() / "bed.csv");
        std::string line;
        std::getline(settled, line);
        bed << line << ",vx,vy,vz\n";
        for (std::size_t k = 0; std::getline(settled, line); ++k) {
            bed << line << (k == 0 ? ",1e5,0,0\n" : ",0,0,0\n");
        }
    }
    EXPECT_NE(runIn(folder.path(), 2, "out"), 0);
    const std::string log = readText(folder.path() / "log-out.txt");
    EXPECT_EQ(linesWith(log, "tdem: error:"), 1U) << log;
    EXPECT_NE(log.find("particle 0 is outside the container"), std::string::npos) << log;
    expectNothingHalfWritten(folder.path() / "out");
}

// Rank 0 alone writes: an output folder it cannot make is every rank's error, said once.
TEST(MpiBadInput, AnOutputFolderRankZeroCannotMakeEndsEveryRank) {
    if (!mpiAvailable()) {
        GTEST_SKIP() << "a build without MPI";
    }
    const MpiRunFolder folder("outfile");
    std::ofstream(folder.path() / "plain") << "a file, not a folder\n";
    EXPECT_NE(runIn(folder.path(), 2, "plain/out"), 0);
    const std::string log = readText(folder.path() / logName("plain/out"));
    EXPECT_EQ(linesWith(log, "tdem: error:"), 1U) << log;
}

} // namespace
