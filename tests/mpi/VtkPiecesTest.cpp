// ParaView frames in pieces under mpirun (output.vtk_pieces = true): every rank writes its own
// particles as one .vtp, rank 0 the .pvtp index naming every piece and the .pvd naming the .pvtp.
// Parsed here as XML text: the pieces, joined, must hold the one-file frame's particles (the
// whole bed gathered on rank 0), each particle's line of every array the same text, with each
// piece in id order; a rank that owns no particle writes a valid empty piece. (VTK's own reader
// reads such a frame in tests/unit/io/VtkReadBackTest.cpp.)

#include "mpi/Distributed.hpp"
#include "tdem/workflow/StageOutput.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace tdem {
namespace {

constexpr double kPiecesSpacing = 0.001;
constexpr double kPiecesRadius = 0.0005;

/// 6 x 6 x 4 spheres on a 1 mm lattice, the layers sliding sideways, so that after some steps
/// forces, spins and springs are not zero and particles have crossed the planes.
Particles piecesBed() {
    Particles p;
    for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 6; ++j) {
            for (int i = 0; i < 6; ++i) {
                const std::size_t n = p.add(Vec3{i + 0.5, j + 0.5, k + 0.5} * kPiecesSpacing,
                                            kPiecesRadius, 0, 300.0 + i + 0.1 * j + 0.01 * k);
                p.velocity[n] = Vec3{0.05 * (k % 2 == 0 ? 1 : -1), 0.02 * (j % 3 - 1), 0.0};
            }
        }
    }
    return p;
}

std::string piecesReadText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// One .vtp as text: its point count and each DataArray's lines (the TIME field's one value,
/// each point's line of the point data, the points, the vertices), by name.
struct VtkPieceText {
    bool read = false;
    std::size_t points = 0;
    std::map<std::string, std::vector<std::string>> arrays;
};

VtkPieceText parsePiece(const std::filesystem::path& path) {
    VtkPieceText piece;
    const std::string text = piecesReadText(path);
    const std::string points_key = "<Piece NumberOfPoints=\"";
    const std::size_t points_at = text.find(points_key);
    if (text.rfind("<?xml", 0) != 0 || points_at == std::string::npos) {
        return piece;
    }
    const std::size_t digits = points_at + points_key.size();
    const std::string points = text.substr(digits, text.find('"', digits) - digits);
    const std::string verts = "\" NumberOfVerts=\"" + points + "\""; // one vertex per point
    if (text.compare(digits + points.size(), verts.size(), verts) != 0) {
        return piece;
    }
    piece.read = true;
    piece.points = std::stoul(points);
    // Each <DataArray ... Name="..." ...>values</DataArray>, found by hand: std::regex recurses
    // once per character of a long array's values and overflows the stack under ASan.
    for (std::size_t at = text.find("<DataArray "); at != std::string::npos;
         at = text.find("<DataArray ", at + 1)) {
        const std::size_t tag_end = text.find('>', at);
        const std::size_t name = text.find("Name=\"", at);
        const std::size_t end = text.find("</DataArray>", tag_end);
        if (tag_end == std::string::npos || name == std::string::npos || name > tag_end ||
            end == std::string::npos) {
            piece.read = false;
            return piece;
        }
        const std::size_t name_begin = name + 6;
        std::vector<std::string>& lines =
            piece.arrays[text.substr(name_begin, text.find('"', name_begin) - name_begin)];
        std::istringstream values(text.substr(tag_end + 1, end - tag_end - 1));
        for (std::string line; std::getline(values, line);) {
            if (line.find_first_not_of(' ') != std::string::npos) {
                lines.push_back(line);
            }
        }
    }
    return piece;
}

/// Every match of `pattern`'s first group in `text`.
std::vector<std::string> piecesMatches(const std::string& text, const std::regex& pattern) {
    std::vector<std::string> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
         it != std::sregex_iterator(); ++it) {
        out.push_back((*it)[1].str());
    }
    return out;
}

/// A folder every rank names alike and no other run of the suite does (rank 0's process id).
std::filesystem::path piecesFolder(const Communicator& comm) {
    std::vector<double> pid{static_cast<double>(::getpid())};
    const double root_pid = comm.allGather(pid)[0];
    return std::filesystem::temp_directory_path() /
           ("tdem-mpi-vtk-pieces-" + std::to_string(static_cast<long>(root_pid)));
}

/// The point-data names of a piece, in its order, then "position": what the index declares.
std::vector<std::string> piecesDeclaredArrays() {
    return {"radius",    "velocity", "angular_velocity", "force", "temperature",
            "heat_flow", "id",       "position"};
}

/// Checks (on rank 0) frame `frame` of `pieces_dir`'s series against `one_file`, the same bed
/// written whole: the .pvd names the .pvtp, the .pvtp every rank's piece and the arrays, and the
/// pieces joined hold every particle of the whole frame with the same text. Returns the pieces'
/// point counts.
std::vector<std::size_t> expectPiecesJoinToTheWholeFrame(const std::filesystem::path& pieces_dir,
                                                         const std::string& frame,
                                                         const std::filesystem::path& one_file,
                                                         int ranks) {
    const VtkPieceText whole = parsePiece(one_file);
    EXPECT_TRUE(whole.read) << one_file;
    std::map<std::string, std::size_t> row_of; // id -> the whole frame's row
    const std::vector<std::string>& whole_ids = whole.arrays.at("id");
    for (std::size_t k = 0; k < whole_ids.size(); ++k) {
        row_of[whole_ids[k]] = k;
    }
    const std::string index = piecesReadText(pieces_dir / (frame + ".pvtp"));
    EXPECT_NE(index.find("<VTKFile type=\"PPolyData\""), std::string::npos) << index;
    static const std::regex declared(R"re(<PDataArray [^>]*Name="([^"]*)")re");
    EXPECT_EQ(piecesMatches(index, declared), piecesDeclaredArrays());
    static const std::regex source(R"re(<Piece Source="([^"]*)"/>)re");
    const std::vector<std::string> sources = piecesMatches(index, source);
    EXPECT_EQ(sources.size(), static_cast<std::size_t>(ranks));
    std::vector<std::size_t> counts;
    std::size_t joined = 0;
    for (std::size_t r = 0; r < sources.size(); ++r) {
        EXPECT_EQ(sources[r], frame + "/" + frame + "_" + std::to_string(r) + ".vtp");
        const VtkPieceText piece = parsePiece(pieces_dir / sources[r]);
        EXPECT_TRUE(piece.read) << sources[r];
        counts.push_back(piece.points);
        EXPECT_EQ(piece.arrays.at("TIME"), whole.arrays.at("TIME"));
        const std::vector<std::string>& ids = piece.arrays.at("id");
        EXPECT_EQ(ids.size(), piece.points);
        for (std::size_t k = 0; k < ids.size(); ++k) {
            EXPECT_EQ(piece.arrays.at("connectivity").at(k), std::to_string(k));
            EXPECT_EQ(piece.arrays.at("offsets").at(k), std::to_string(k + 1));
            if (k > 0) {
                EXPECT_LT(std::stoul(ids[k - 1]), std::stoul(ids[k])) << "id order in a piece";
            }
            const auto row = row_of.find(ids[k]);
            EXPECT_NE(row, row_of.end()) << "id " << ids[k] << " is not in the whole frame";
            if (row == row_of.end()) {
                continue;
            }
            for (const std::string& name : piecesDeclaredArrays()) {
                EXPECT_EQ(piece.arrays.at(name).at(k), whole.arrays.at(name).at(row->second))
                    << name << " of id " << ids[k];
            }
            row_of.erase(row); // each particle in one piece only
        }
        joined += ids.size();
    }
    EXPECT_EQ(joined, whole.points);
    EXPECT_TRUE(row_of.empty()) << row_of.size() << " particles in no piece";
    return counts;
}

/// Writes one frame of `run` whole and two in pieces, then checks them on rank 0; returns the
/// pieces' point counts (on rank 0).
std::vector<std::size_t> writeAndCheckPieces(DistributedDem& run) {
    const Communicator comm;
    const std::filesystem::path dir = piecesFolder(comm);
    if (comm.rank() == 0) {
        std::filesystem::remove_all(dir);
    }
    BedView view(run);
    StageOutput one_file = openStageOutput(view, dir / "one-file", Frames::one_file);
    StageOutput pieces = openStageOutput(view, dir / "pieces", Frames::pieces);
    writeFrame(view, one_file);
    writeFrame(view, pieces);
    writeFrame(view, pieces); // every rank goes on to the next frame's folder
    std::vector<std::size_t> counts;
    if (comm.rank() == 0) {
        const std::filesystem::path whole = dir / "one-file" / "frames_000000.vtp";
        static const std::regex dataset(R"re(<DataSet [^>]*file="([^"]*)")re");
        EXPECT_EQ(piecesMatches(piecesReadText(dir / "pieces" / "frames.pvd"), dataset),
                  (std::vector<std::string>{"frames_000000.pvtp", "frames_000001.pvtp"}));
        try { // a missing array must fail the test, not skip the collective below
            expectPiecesJoinToTheWholeFrame(dir / "pieces", "frames_000000", whole, comm.size());
            counts = expectPiecesJoinToTheWholeFrame(dir / "pieces", "frames_000001", whole,
                                                     comm.size());
        } catch (const std::exception& e) {
            ADD_FAILURE() << "a frame lacks a part: " << e.what();
        }
    }
    comm.maxOf(0.0); // rank 0 has read every file
    if (comm.rank() == 0) {
        std::filesystem::remove_all(dir);
    }
    return counts;
}

TEST(MpiVtkPieces, ThePiecesJoinedHoldTheOneFileFrameTextForText) {
    const Communicator comm;
    DistributedDem run(piecesBed(), test::floorAtZero(), {Material{}},
                       test::smallBedSettings(kPiecesRadius));
    run.solver().run(200);
    const std::vector<std::size_t> counts = writeAndCheckPieces(run);
    if (comm.rank() == 0) {
        EXPECT_EQ(counts.size(), static_cast<std::size_t>(comm.size()));
        EXPECT_EQ(std::count(counts.begin(), counts.end(), 0U), 0) << "every rank owns a share";
    }
}

// A stage resumed from a checkpoint at t1 goes on with its series in pieces: rank 0 reads the
// .pvd and keeps the frames up to t1, and every rank numbers the next frame as rank 0 does. A rank
// that numbered it alone (from 0) would write its piece into frame 0's folder, and frame 2 (the
// one written after the checkpoint, replaced) would keep that rank's old piece.
TEST(MpiVtkPieces, AResumedSeriesNumbersTheNextFrameAlikeOnEveryRank) {
    const Communicator comm;
    const std::filesystem::path dir = piecesFolder(comm).string() + "-resumed";
    if (comm.rank() == 0) {
        std::filesystem::remove_all(dir);
    }
    DistributedDem run(piecesBed(), test::floorAtZero(), {Material{}},
                       test::smallBedSettings(kPiecesRadius));
    BedView view(run);
    double checkpoint_time = 0.0;
    {
        StageOutput killed = openStageOutput(view, dir, Frames::pieces);
        for (int frame = 0; frame < 3; ++frame) {
            run.solver().run(20);
            writeFrame(view, killed);
            checkpoint_time = frame == 1 ? view.time() : checkpoint_time;
        }
    }
    run.solver().run(20);
    StageOutput resumed = openStageOutput(view, dir, Frames::pieces);
    resumed.resumeAt(comm, checkpoint_time);
    writeFrame(view, resumed);
    if (comm.rank() == 0) {
        const std::vector<VtkFrame> frames =
            pvdFrames(piecesReadText(dir / "frames.pvd"), "frames.pvd");
        ASSERT_EQ(frames.size(), 3U);
        EXPECT_EQ(frames[1].time, checkpoint_time);
        EXPECT_EQ(frames[2].file, "frames_000002.pvtp");
        EXPECT_EQ(frames[2].time, view.time());
        for (int r = 0; r < comm.size(); ++r) {
            const std::string piece = "frames_000002_" + std::to_string(r) + ".vtp";
            EXPECT_EQ(parsePiece(dir / "frames_000002" / piece).arrays["TIME"],
                      std::vector<std::string>{fmt::format("{:.17g}", view.time())})
                << piece << " is not the resumed frame's";
        }
        EXPECT_FALSE(std::filesystem::exists(dir / "frames_000003"));
    }
    comm.maxOf(0.0); // rank 0 has read every file
    if (comm.rank() == 0) {
        std::filesystem::remove_all(dir);
    }
}

// A sheet of spheres at one x on a grid of slabs along x: no plane can cut it (the balance moves
// planes between particles), so one rank owns the sheet and the others own nothing. Each of them
// still writes its piece, with no point, and the index names it.
TEST(MpiVtkPieces, ARankWithoutParticlesWritesAnEmptyPiece) {
    const Communicator comm;
    Particles sheet;
    for (int k = 0; k < 8; ++k) {
        for (int j = 0; j < 8; ++j) {
            sheet.add(Vec3{0.5, j + 0.5, k + 0.5} * kPiecesSpacing, kPiecesRadius, 0, 300.0 + j);
        }
    }
    Vec3 low;
    Vec3 high;
    boundingBox(sheet, low, high);
    const DomainGrid grid(GridShape{{comm.size(), 1, 1}}, low - Vec3{0.001, 0, 0}, high);
    DistributedDem run(sheet, test::floorAtZero(), {Material{}},
                       test::smallBedSettings(kPiecesRadius), grid);
    const std::vector<std::size_t> counts = writeAndCheckPieces(run);
    if (comm.rank() == 0) {
        EXPECT_EQ(std::count(counts.begin(), counts.end(), 0U), comm.size() - 1);
    }
}

} // namespace
} // namespace tdem
