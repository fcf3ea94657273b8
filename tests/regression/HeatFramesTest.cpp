// The static heat stage's ParaView frames (output.vtk): each heated bed's series holds the bed
// with its temperatures at t = 0, at each profile time and at the end, in either form (one file
// per frame, or pieces). The first frame is the initial temperature and the last is the bed's
// state.csv, bit for bit. (Under mpirun: MpiRunTest's MpiHeatRun.)

#include "HeatFrameCheck.hpp"
#include "MpiCommand.hpp"

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace {

namespace fs = std::filesystem;

void expectFramesOfTheHeatedBed(const std::string& name, const std::string& extra_output) {
    const tdem::test::TempDir dir(name);
    tdem::test::writeText(dir / "case.toml",
                          tdem::test::pressedBedHeatCase() + "vtk = true\n" + extra_output);
    fs::copy_file(fs::path(TDEM_TEST_DATA_DIR) / "pressed-bed-800.csv", dir / "bed.csv");
    const std::string command = "cd '" + dir.path().string() + "' && " +
                                tdem::test::tdemOnRanks(0, "run case.toml -q -j 1 --no-plots") +
                                " > log.txt 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << tdem::test::readText(dir / "log.txt");
    // The default initial temperature, 300 K.
    tdem::test::expectHeatFrames(dir / "out/heat", {0.0, 5.0, 20.0}, 300.0);
}

TEST(HeatFrames, EachFrameHoldsTheBedsTemperaturesTheLastItsStateCsv) {
    expectFramesOfTheHeatedBed("heat-frames", "");
}

TEST(HeatFrames, InPiecesToo) {
    expectFramesOfTheHeatedBed("heat-frames-pieces", "vtk_pieces = true\n");
}

} // namespace
