#include "tdem/io/Vtk.hpp"

#include "TestFiles.hpp"
#include "tdem/core/Error.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace tdem {
namespace {

Particles threeSpheres() {
    Particles p;
    for (int k = 0; k < 3; ++k) {
        const std::size_t i = p.add({0.1 * k, 0.2, 1.0 / 3.0 + k}, 0.002 * (k + 1), 0, 300.0 + k);
        p.velocity[i] = {1.0 * k, -2.0, 0.1};
        p.force[i] = {0.0, 0.0, -9.81 * k};
        p.heat_flow[i] = 0.01 * k;
        p.id[i] = static_cast<std::uint32_t>(10 + k);
    }
    return p;
}

// The check uses Python's xml.etree (Debian's /usr/bin/python3 always has it) rather than a C++
// XML library, which tdem does not otherwise need. It parses the file as XML, walks the VTK
// structure ParaView reads, and prints values back with repr() for an exact comparison.
constexpr const char* vtp_check = R"(
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "VTKFile" and root.get("type") == "PolyData"
piece = root.find("PolyData/Piece")
n = int(piece.get("NumberOfPoints"))
assert int(piece.get("NumberOfVerts")) == n
arrays = {a.get("Name"): a for a in piece.find("PointData")}
def values(a): return a.text.split()
for name, comps in [("radius", 1), ("velocity", 3), ("angular_velocity", 3), ("force", 3),
                    ("temperature", 1), ("heat_flow", 1), ("id", 1)]:
    assert int(arrays[name].get("NumberOfComponents")) == comps, name
    assert len(values(arrays[name])) == n * comps, name
points = [float(v) for v in values(piece.find("Points/DataArray"))]
assert len(points) == 3 * n
verts = {a.get("Name"): [int(v) for v in values(a)] for a in piece.find("Verts")}
assert verts["connectivity"] == list(range(n)) and verts["offsets"] == list(range(1, n + 1))
time = float(root.find("PolyData/FieldData/DataArray").text)
print(n, repr(time), repr(points[2]), repr(points[5]), values(arrays["id"])[2],
      repr(float(values(arrays["force"])[8])), repr(float(values(arrays["radius"])[1])))
)";

constexpr const char* pvd_check = R"(
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.get("type") == "Collection"
print(";".join(d.get("timestep") + "=" + d.get("file") for d in root.find("Collection")))
)";

TEST(Vtk, FrameIsValidXmlWithEveryArray) {
    if (!test::havePython()) {
        GTEST_SKIP() << "/usr/bin/python3 not found";
    }
    test::TempDir dir("vtp");
    writeVtp(dir / "frame.vtp", threeSpheres(), 0.125);
    const auto output = test::runPython(dir.path(), vtp_check, dir / "frame.vtp");
    ASSERT_TRUE(output) << test::readText(dir / "frame.vtp");
    // z of sphere 0 is 1/3 and of sphere 1 is 4/3: both must come back exactly.
    EXPECT_EQ(*output, "3 0.125 0.3333333333333333 1.3333333333333333 12 -19.62 0.004\n");
}

TEST(Vtk, SeriesListsFramesWithTimesAndResumes) {
    if (!test::havePython()) {
        GTEST_SKIP() << "/usr/bin/python3 not found";
    }
    test::TempDir dir("pvd");
    const Particles p = threeSpheres();
    {
        VtkSeries series(dir.path(), "settle");
        EXPECT_EQ(series.append(p, 0.0), dir / "settle_000000.vtp");
        series.append(p, 0.01);
        series.append(p, 0.02);
        EXPECT_EQ(series.frames().size(), 3u);
    }
    auto output = test::runPython(dir.path(), pvd_check, dir / "settle.pvd");
    ASSERT_TRUE(output);
    EXPECT_EQ(*output, "0=settle_000000.vtp;0.01=settle_000001.vtp;0.02=settle_000002.vtp\n");

    // A run killed after its checkpoint at t = 0.01 resumes there: the frame written after the
    // checkpoint is dropped and the next one takes its number.
    VtkSeries resumed(dir.path(), "settle");
    EXPECT_EQ(resumed.resumeAt(0.01), 2u);
    resumed.append(p, 0.015);
    output = test::runPython(dir.path(), pvd_check, dir / "settle.pvd");
    ASSERT_TRUE(output);
    EXPECT_EQ(
        *output,
        "0=settle_000000.vtp;0.01=settle_000001.vtp;0.014999999999999999=settle_000002.vtp\n");
}

// The index of a frame in pieces, as XML: its type, the arrays it declares (those of a piece, in
// a piece's order), and its pieces' files; then each piece's point count.
constexpr const char* pvtp_check = R"(
import os, sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.get("type") == "PPolyData", root.get("type")
index = root.find("PPolyData")
print(" ".join(a.get("Name") + ":" + a.get("NumberOfComponents")
               for a in list(index.find("PPointData")) + list(index.find("PPoints"))))
for piece in index.findall("Piece"):
    source = piece.get("Source")
    frame = ET.parse(os.path.join(os.path.dirname(sys.argv[1]), source)).getroot()
    print(source, frame.find("PolyData/Piece").get("NumberOfPoints"))
)";

TEST(Vtk, FrameInPiecesIsAnIndexOfItsPiecesInTheSeries) {
    if (!test::havePython()) {
        GTEST_SKIP() << "/usr/bin/python3 not found";
    }
    test::TempDir dir("pvtp");
    const Particles p = threeSpheres();
    VtkSeries series(dir.path(), "frames");
    series.append(p, 0.0); // frames of either form may follow one another in a series
    EXPECT_EQ(series.pieceFolder(), dir / "frames_000001");
    std::filesystem::create_directories(series.pieceFolder());
    EXPECT_EQ(series.writePiece(0, p, 0.5), dir / "frames_000001" / "frames_000001_0.vtp");
    series.writePiece(1, Particles{}, 0.5); // a rank that owns no particle
    EXPECT_EQ(series.appendIndex(2, 0.5), dir / "frames_000001.pvtp");
    auto output = test::runPython(dir.path(), pvtp_check, dir / "frames_000001.pvtp");
    ASSERT_TRUE(output) << test::readText(dir / "frames_000001.pvtp");
    EXPECT_EQ(*output, "radius:1 velocity:3 angular_velocity:3 force:3 temperature:1 heat_flow:1 "
                       "id:1 position:3\n"
                       "frames_000001/frames_000001_0.vtp 3\n"
                       "frames_000001/frames_000001_1.vtp 0\n");
    output = test::runPython(dir.path(), pvd_check, dir / "frames.pvd");
    ASSERT_TRUE(output);
    EXPECT_EQ(*output, "0=frames_000000.vtp;0.5=frames_000001.pvtp\n");

    // A rank that writes pieces but not the index counts the frame and writes no .pvd.
    VtkSeries counting(dir.path(), "other");
    counting.countIndex(0.5);
    EXPECT_EQ(counting.pieceFolder(), dir / "other_000001");
    EXPECT_EQ(counting.frames().size(), 1U);
    EXPECT_FALSE(std::filesystem::exists(counting.pvdPath()));
}

/// The times (as std::to_string writes them) and files a series lists, as "time=file;...".
std::string seriesListing(const std::vector<VtkFrame>& frames) {
    std::string out;
    for (const VtkFrame& frame : frames) {
        out += std::to_string(frame.time) + "=" + frame.file + ";";
    }
    return out;
}

// A run killed after its checkpoint at t = 0.2 had written frames at 0.3 and 0.4: resumed there,
// each form of the series keeps the frames up to 0.2 (the one at 0.2 too: it was written before
// the checkpoint) and numbers its next frame after them, whatever the form of the frames before.
TEST(Vtk, ResumeKeepsTheFramesUpToTheCheckpointInEitherForm) {
    test::TempDir dir("pvd-resume");
    const Particles p = threeSpheres();
    {
        VtkSeries one_file(dir.path(), "one");
        VtkSeries pieces(dir.path(), "pieces");
        for (const double time : {0.0, 0.1, 0.2, 0.3, 0.4}) {
            one_file.append(p, time);
            std::filesystem::create_directories(pieces.pieceFolder());
            pieces.writePiece(0, p, time);
            pieces.appendIndex(1, time);
        }
    }
    VtkSeries one_file(dir.path(), "one");
    EXPECT_EQ(one_file.resumeAt(0.2), 3U);
    EXPECT_EQ(seriesListing(one_file.frames()),
              "0.000000=one_000000.vtp;0.100000=one_000001.vtp;0.200000=one_000002.vtp;");
    EXPECT_EQ(one_file.append(p, 0.25), dir / "one_000003.vtp");
    EXPECT_EQ(seriesListing(pvdFrames(test::readText(one_file.pvdPath()), "one.pvd")),
              "0.000000=one_000000.vtp;0.100000=one_000001.vtp;0.200000=one_000002.vtp;"
              "0.250000=one_000003.vtp;");

    VtkSeries pieces(dir.path(), "pieces");
    EXPECT_EQ(pieces.resumeAt(0.2), 3U);
    EXPECT_EQ(pieces.pieceFolder(), dir / "pieces_000003");
    std::filesystem::create_directories(pieces.pieceFolder());
    pieces.writePiece(0, p, 0.25);
    EXPECT_EQ(pieces.appendIndex(1, 0.25), dir / "pieces_000003.pvtp");
    EXPECT_EQ(seriesListing(pvdFrames(test::readText(pieces.pvdPath()), "pieces.pvd")),
              "0.000000=pieces_000000.pvtp;0.100000=pieces_000001.pvtp;"
              "0.200000=pieces_000002.pvtp;0.250000=pieces_000003.pvtp;");

    // Resumed before the first frame: none kept, the series starts again at 0.
    VtkSeries early(dir.path(), "one");
    EXPECT_EQ(early.resumeAt(-1.0), 0U);
    EXPECT_EQ(early.pieceFolder(), dir / "one_000000");
}

// The frames another rank kept: the next is numbered after the highest listed, even where the
// list skips a number, so no frame file is written twice.
TEST(Vtk, ContinuingAListNumbersAfterItsHighestFrame) {
    test::TempDir dir("pvd-continue");
    VtkSeries series(dir.path(), "frames");
    series.continueWith({{0.0, "frames_000000.pvtp"}, {0.5, "frames_000004.pvtp"}});
    EXPECT_EQ(series.pieceFolder(), dir / "frames_000005");
    EXPECT_EQ(series.frames().size(), 2U);
}

TEST(Vtk, AnUnreadablePvdIsRefusedNamingIt) {
    const std::string text = "<Collection>\n<DataSet timestep=\"0.1\" file=\"a.vtp\"/>\n"
                             "<DataSet timestep=\"soon\" file=\"b.vtp\"/>\n</Collection>\n";
    try {
        pvdFrames(text, "out/settle/frames.pvd");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("out/settle/frames.pvd"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("DataSet 2"), std::string::npos) << e.what();
    }
    // Entities in a file name come back as the characters they stand for.
    const std::vector<VtkFrame> frames =
        pvdFrames("<DataSet timestep=\"1e-3\" group=\"\" file=\"a&amp;b.vtp\"/>", "x.pvd");
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].time, 1e-3);
    EXPECT_EQ(frames[0].file, "a&b.vtp");
}

TEST(Vtk, ResumeWithoutAPvdStartsAfresh) {
    test::TempDir dir("pvd-none");
    VtkSeries series(dir.path(), "heat");
    EXPECT_EQ(series.resumeAt(1.0), 0u);
    EXPECT_TRUE(series.frames().empty());
}

} // namespace
} // namespace tdem
