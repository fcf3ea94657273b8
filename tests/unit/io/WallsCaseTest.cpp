// [walls.bottom], [walls.side], [walls.plate]: each container wall's own friction and elastic
// constants over [wall_material] (or [material]), read, written back and refused when wrong.
#include "CaseFileError.hpp"
#include "tdem/config/CaseConfig.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/workflow/Pipeline.hpp"

#include <gtest/gtest.h>
#include <string>

namespace tdem {
namespace {

TEST(WallsCase, NoTablesGiveEveryWallTheWallMaterial) {
    const CaseConfig c = parseCaseString("[wall_material]\nfriction = 0.2\n");
    for (std::size_t w = 0; w < kContainerWalls.size(); ++w) {
        EXPECT_TRUE(c.walls[w].empty()) << kContainerWalls[w];
        const Material m = wallMaterial(c, w);
        EXPECT_EQ(m.friction, 0.2);
        EXPECT_EQ(m.youngs_modulus, c.material.youngs_modulus);
    }
    // Without [wall_material] the walls are of the particles' material.
    EXPECT_EQ(wallMaterial(parseCaseString(""), 1).friction, 0.3);
}

TEST(WallsCase, AWallTableOverridesOnlyItsOwnKeys) {
    const CaseConfig c = parseCaseString(R"(
[wall_material]
restitution = 0.5
[walls.side]
friction = 0
[walls.plate]
youngs_modulus = 2e11
poisson_ratio = 0.3
restitution = 0.9
)");
    const Material bottom = wallMaterial(c, 0);
    const Material side = wallMaterial(c, 1);
    const Material plate = wallMaterial(c, 2);
    EXPECT_EQ(bottom.friction, 0.3);
    EXPECT_EQ(side.friction, 0.0);
    EXPECT_EQ(side.restitution, 0.5); // from [wall_material]
    EXPECT_EQ(plate.friction, 0.3);
    EXPECT_EQ(plate.youngs_modulus, 2e11);
    EXPECT_EQ(plate.poisson_ratio, 0.3);
    EXPECT_EQ(plate.restitution, 0.9);
    EXPECT_EQ(plate.density, c.material.density);
}

TEST(WallsCase, WrittenCaseReadsBackTheSameWalls) {
    const CaseConfig c =
        parseCaseString("[walls.bottom]\nrestitution = 0.7\n[walls.side]\nfriction = 0.0\n");
    const std::string printed = toToml(c);
    EXPECT_NE(printed.find("[walls.side]\nfriction = 0.0\n"), std::string::npos) << printed;
    EXPECT_EQ(printed.find("[walls.plate]"), std::string::npos) << "an empty table was written";
    const CaseConfig again = parseCaseString(printed);
    for (std::size_t w = 0; w < kContainerWalls.size(); ++w) {
        EXPECT_EQ(again.walls[w].friction, c.walls[w].friction);
        EXPECT_EQ(again.walls[w].restitution, c.walls[w].restitution);
        EXPECT_EQ(again.walls[w].youngs_modulus, c.walls[w].youngs_modulus);
        EXPECT_EQ(again.walls[w].poisson_ratio, c.walls[w].poisson_ratio);
    }
    EXPECT_EQ(toToml(again), printed);
    // A case without the tables writes none, so its case.toml (and checkpoints) read as before.
    EXPECT_EQ(toToml(parseCaseString("")).find("walls"), std::string::npos);
}

TEST(WallsCase, CheckPrintsTheFrictionOfEachWallsContacts) {
    // The pair's friction is the smaller of the two materials': 0.3 from the spheres.
    const std::string text = describeCase(
        parseCaseString("[walls.side]\nfriction = 0\n[walls.plate]\nfriction = 0.5\n"));
    test::expectContains(text, "bottom 0.3, side 0, plate 0.3");
}

TEST(WallsCase, BadWallsAreRefusedNamingTheKey) {
    const auto error = test::caseFileError;
    test::expectContains(error("[walls.side]\nfriction = -0.1\n"),
                         "case.toml:2: 'walls.side.friction': expected a friction coefficient "
                         ">= 0, got -0.1");
    test::expectContains(error("[walls.plate]\npoisson_ratio = 0.5\n"),
                         "'walls.plate.poisson_ratio': expected a Poisson ratio in (-1, 0.5)");
    test::expectContains(
        error("[walls.bottom]\nrestitution = 0\n"),
        "'walls.bottom.restitution': expected a restitution coefficient in (0, 1]");
    test::expectContains(error("[walls.bottom]\nyoungs_modulus = 0\n"),
                         "'walls.bottom.youngs_modulus': expected a Young's modulus > 0 [Pa]");
    test::expectContains(error("[walls.side]\nfricton = 0\n"),
                         "'walls.side.fricton': unknown key in [walls.side]; did you mean "
                         "'friction'?");
    test::expectContains(error("[walls.side]\ndensity = 1000\n"), "unknown key in [walls.side]");
    test::expectContains(error("[walls.floor]\nfriction = 0\n"),
                         "'walls.floor': unknown wall in [walls.<name>]");
    test::expectContains(error("[walls]\nside = 0.1\n"),
                         "'walls.side': expected a table [walls.side]");
    test::expectContains(
        error("[container]\ntype = \"none\"\n[particles]\nfile = \"b.csv\"\n[walls.side]\n"
              "friction = 0\n"),
        "[walls.side] is a wall of the cylinder: set container.type = \"cylinder\"");
}

} // namespace
} // namespace tdem
