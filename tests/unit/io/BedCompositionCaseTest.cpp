// [materials.<name>] and [particles]' size distribution and material mixture: read, printed back
// the same (toToml), refused with the key, line and what to do; the material column of a CSV bed.
#include "../ErrorMessage.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/io/ParticleFile.hpp"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace tdem {
namespace {

constexpr const char* kMixedCase = R"([material]
conductivity = 1.0
[materials.steel]
density = 7800.0
youngs_modulus = 2.0e11
conductivity = 16.0
[materials.copper]
conductivity = 400.0
[particles]
count = 300
size_distribution = "discrete"
radii = [0.001, 0.002]
radius_fractions = [0.3, 0.7]
fractions_by = "number"
materials = ["default", "steel"]
material_fractions = [0.25, 0.75]
)";

TEST(BedCompositionCase, ReadsNamedMaterialsOverMaterial) {
    const CaseConfig c = parseCaseString(kMixedCase, "case.toml");
    ASSERT_EQ(c.materials.size(), 2u);
    // A table of tables reads in name order.
    EXPECT_EQ(c.materials[0].name, "copper");
    EXPECT_EQ(c.materials[0].material.conductivity, 400.0);
    EXPECT_EQ(c.materials[0].material.density, 2500.0); // [material]'s
    EXPECT_EQ(c.materials[1].name, "steel");
    EXPECT_EQ(c.materials[1].material.youngs_modulus, 2.0e11);
    EXPECT_EQ(c.materials[1].material.friction, c.material.friction);
    EXPECT_EQ(sphereMaterialNames(c), (std::vector<std::string>{"default", "copper", "steel"}));
    // The spheres' three, then the walls bottom, side and plate.
    EXPECT_EQ(caseMaterials(c).size(), 6u);
    EXPECT_EQ(wallMaterialIndex(c, 0), 3);
    EXPECT_EQ(wallMaterialIndex(c, 2), 5);
    EXPECT_EQ(caseMaterials(c)[3].conductivity, c.material.conductivity);
}

TEST(BedCompositionCase, ReadsSizesAndMixture) {
    const CaseConfig c = parseCaseString(kMixedCase, "case.toml");
    const SizeDistribution& d = c.particles.size;
    EXPECT_EQ(d.kind, SizeDistributionKind::Discrete);
    EXPECT_EQ(d.radii, (std::vector<double>{0.001, 0.002}));
    EXPECT_EQ(d.fractions_by, FractionBasis::Number);
    EXPECT_EQ(c.particles.mixture.names, (std::vector<std::string>{"default", "steel"}));
    const CaseConfig normal = parseCaseString("[particles]\ncount = 500\n"
                                              "size_distribution = \"lognormal\"\n"
                                              "mean_radius = 0.002\nradius_std = 0.0004\n"
                                              "min_radius = 0.001\nmax_radius = 0.004\n"
                                              "materials = [\"default\"]\n");
    EXPECT_EQ(normal.particles.size.kind, SizeDistributionKind::LogNormal);
    EXPECT_EQ(normal.particles.size.radius_std, 0.0004);
    EXPECT_EQ(normal.particles.mixture.fractions, std::vector<double>{1.0});
}

TEST(BedCompositionCase, PrintedCaseReadsBackTheSame) {
    for (const char* text : {kMixedCase,
                             "[particles]\nsize_distribution = \"normal\"\nmean_radius = 0.002\n"
                             "radius_std = 0.0003\nmin_radius = 0.0015\nmax_radius = 0.0025\n",
                             "[particles]\nsize_distribution = \"discrete\"\nradii = [0.001]\n"
                             "radius_fractions = [1.0]\n"}) {
        const CaseConfig c = parseCaseString(text, "case.toml");
        const std::string printed = toToml(c);
        const CaseConfig again = parseCaseString(printed, "printed.toml");
        EXPECT_EQ(toToml(again), printed);
        EXPECT_EQ(again.particles.size.radii, c.particles.size.radii);
        EXPECT_EQ(again.particles.size.fractions, c.particles.size.fractions);
        EXPECT_EQ(again.particles.size.max_radius, c.particles.size.max_radius);
        EXPECT_EQ(again.particles.mixture.names, c.particles.mixture.names);
        EXPECT_EQ(again.materials.size(), c.materials.size());
    }
    // A case without the new keys prints none of them.
    const std::string plain = toToml(parseCaseString("", "case.toml"));
    for (const char* key : {"size_distribution", "materials", "[materials."}) {
        EXPECT_EQ(plain.find(key), std::string::npos) << key;
    }
}

struct BadComposition {
    const char* toml;
    int line;
    std::vector<std::string> expected;
};

const BadComposition bad_compositions[] = {
    {"[particles]\nmaterials = [\"steel\"]\n",
     2,
     {"'particles.materials'", "unknown material \"steel\"", "[materials.steel]"}},
    {"[materials.steel]\ndensity = 7800.0\n[particles]\nmaterials = [\"default\", \"steel\"]\n"
     "material_fractions = [0.5, 0.6]\n",
     5,
     {"'particles.material_fractions'", "summing to 1, got a sum of 1.1"}},
    {"[materials.steel]\n[particles]\nmaterials = [\"default\", \"steel\"]\n",
     3,
     {"'particles.materials'", "need 'material_fractions'"}},
    {"[particles]\nmaterials = [\"default\", \"default\"]\nmaterial_fractions = [0.5, 0.5]\n",
     2,
     {"named twice"}},
    {"[materials.default]\ndensity = 1.0\n", 1, {"'materials.default'", "cannot name a material"}},
    {"[materials.2b]\n", 1, {"'materials.2b'", "starts with a letter"}},
    {"[materials.steel]\ndensty = 1.0\n", 2, {"'materials.steel.densty'", "did you mean"}},
    {"[materials.steel]\ndensity = -1.0\n", 2, {"'materials.steel.density'", "a density > 0"}},
    {"[particles]\nsize_distribution = \"normal\"\nmean_radius = 0.002\nradius_std = 0.0002\n",
     1,
     {"'particles.min_radius'", "needs 'min_radius'"}},
    {"[particles]\nsize_distribution = \"gauss\"\n", 2, {"unknown value \"gauss\"", "\"normal\""}},
    {"[particles]\nsize_distribution = \"discrete\"\nradius = 0.002\nradii = [0.001]\n"
     "radius_fractions = [1.0]\n",
     3,
     {"'particles.radius'", "belongs to size_distribution = \"mono\""}},
    {"[particles]\nradii = [0.001]\n", 2, {"'particles.radii'", "\"discrete\""}},
    {"[particles]\nsize_distribution = \"discrete\"\nradii = [0.002, 0.001]\n"
     "radius_fractions = [0.5, 0.5]\n",
     3,
     {"'particles.radii'", "strictly ascending"}},
    {"[particles]\nsize_distribution = \"discrete\"\nradii = [0.001, 0.002]\n"
     "radius_fractions = [1.0]\n",
     4,
     {"'particles.radius_fractions'", "expected 2 shares"}},
    {"[particles]\nsize_distribution = \"normal\"\nmean_radius = 0.002\nradius_std = 0.0001\n"
     "min_radius = 0.003\nmax_radius = 0.004\n",
     5,
     {"'particles.min_radius'", "keep only", "widen them"}},
    {"[particles]\nsize_distribution = \"discrete\"\nradii = [0.001, 0.04]\n"
     "radius_fractions = [0.5, 0.5]\n",
     3,
     {"'particles.radii'", "does not fit in the cylinder"}},
    {"[particles]\nfile = \"bed.csv\"\nmaterials = [\"default\"]\n",
     3,
     {"'particles.materials'", "cannot be combined with 'particles.file'"}},
    {"[materials]\nsteel = 1.0\n", 2, {"'materials.steel'", "expected a table"}},
};

class BadCompositionCase : public testing::TestWithParam<BadComposition> {};

TEST_P(BadCompositionCase, NamesLineKeyAndWhatToDo) {
    const BadComposition& bad = GetParam();
    const std::string message = test::messageOf([&] { parseCaseString(bad.toml, "case.toml"); });
    test::expectContains(message, "case.toml:" + std::to_string(bad.line) + ":");
    for (const std::string& part : bad.expected) {
        test::expectContains(message, part);
    }
}

INSTANTIATE_TEST_SUITE_P(Table, BadCompositionCase, testing::ValuesIn(bad_compositions));

TEST(BedCompositionCase, CsvMaterialColumnByIndexOrName) {
    const std::vector<std::string> names{"default", "glass", "steel"};
    const ParticleFileContents read =
        parseParticleText("x,y,z,radius,material\n0,0,0.001,0.001,steel\n0.003,0,0.001,0.001,1\n"
                          "0.006,0,0.001,0.001,default\n",
                          "bed.csv", names);
    EXPECT_TRUE(read.has_material);
    EXPECT_EQ(read.particles.material, (std::vector<std::uint16_t>{2, 1, 0}));
    // Written back by index, read back the same; a bed of material 0 only has no such column.
    const std::string csv = particlesToCsv(read.particles);
    EXPECT_NE(csv.find(",material\n"), std::string::npos);
    EXPECT_EQ(parseParticleText(csv, "state.csv").particles.material, read.particles.material);
    Particles one = read.particles;
    std::fill(one.material.begin(), one.material.end(), std::uint16_t{0});
    EXPECT_EQ(particlesToCsv(one).find("material"), std::string::npos);
}

TEST(BedCompositionCase, CsvUnknownMaterialIsANamedError) {
    const std::vector<std::string> names{"default", "steel"};
    std::string message = test::messageOf([&] {
        parseParticleText("x,y,z,radius,material\n0,0,0.001,0.001,stel\n", "bed.csv", names);
    });
    test::expectContains(message, "bed.csv:2");
    test::expectContains(message, "'material'");
    test::expectContains(message, "unknown material 'stel'");
    test::expectContains(message, "default, steel");
    test::expectContains(message, "[materials.stel]");
    message = test::messageOf(
        [&] { parseParticleText("x,y,z,radius,material\n0,0,0.001,0.001,2\n", "bed.csv", names); });
    test::expectContains(message, "material index 2 is not defined");
    message = test::messageOf(
        [&] { parseParticleText("x,y,z,radius,material\n0,0,0.001,0.001,steel\n", "bed.csv"); });
    test::expectContains(message, "indices only");
}

} // namespace
} // namespace tdem
