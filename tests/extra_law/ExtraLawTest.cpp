// The registry's own test: this build appends SpreadingLaw (laws/SpreadingLaw.hpp, a header as a
// shipped law's would be) to ConductanceLaw through RegisterSpreadingLaw.hpp, the "one line", and
// compiles the library sources that include the registry again with it (tests/CMakeLists.txt).
// With nothing else edited, a case file names the law and sets its parameter, `tdem check`'s
// description lists it, a heat run through runCase (what `tdem run` calls) conducts what the
// law says through a chain of two spheres between the bottom wall and the plate, and the docs
// check asks for its rows. LawRegistryTest.cpp's typed tests run for it in this build as well.
#include "../unit/io/TestFiles.hpp"
#include "../validation/thermal/LawRegistryChecks.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/workflow/Pipeline.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <variant>

namespace tdem {
namespace {

static_assert(std::variant_size_v<ConductanceLaw> == 5);
static_assert(std::is_same_v<std::variant_alternative_t<4, ConductanceLaw>, SpreadingLaw>);

constexpr double extra_radius = 0.002;
constexpr double kappa_extra = 205.0; // [material] conductivity default
constexpr double bottom_overlap = 2e-6;
constexpr double extra_pair_overlap = 3e-6;
constexpr double plate_overlap = 1e-6;
constexpr double spreading_factor = 0.35; // not the default (0.3)

/// Two spheres on the axis, the lower on the bottom wall, the upper under the plate.
struct Chain {
    double z1 = extra_radius - bottom_overlap;
    double z2 = z1 + 2.0 * extra_radius - extra_pair_overlap;
    double plate_z = z2 + extra_radius - plate_overlap;
};

std::string chainCase(const Chain& chain) {
    return fmt::format(R"([container]
radius = 0.01
plate_z = {:.17g}
[particles]
file = "bed.csv"
[heat]
model = "test-spreading"
spreading_factor = {}
solver = "steady"
bottom_temperature = 500.0
top_temperature = 400.0
)",
                       chain.plate_z, spreading_factor);
}

// The chain's steady heat flow from the law's formula written out: three resistances in
// series, a = sqrt(R* delta) (the Hertz radius the law declares; the case names none), R* = R for
// a wall and R / 2 for the pair, each body contributing c / (kappa a).
double chainHeatFlow() {
    const auto r = [](double effective_radius, double overlap) {
        return spreading_factor / (kappa_extra * std::sqrt(effective_radius * overlap));
    };
    const double resistance = r(extra_radius, bottom_overlap) +
                              2.0 * r(0.5 * extra_radius, extra_pair_overlap) +
                              r(extra_radius, plate_overlap);
    return (500.0 - 400.0) / resistance;
}

TEST(ExtraLaw, ACaseNamingItIsCheckedAndRunsToItsConductance) {
    const test::TempDir dir("extra-law");
    const Chain chain;
    test::writeText(dir / "bed.csv",
                    fmt::format("x, y, z, radius\n0, 0, {:.17g}, {}\n0, 0, {:.17g}, {}\n", chain.z1,
                                extra_radius, chain.z2, extra_radius));
    test::writeText(dir / "case.toml", chainCase(chain));

    const CaseConfig config = loadCaseFile(dir / "case.toml");
    ASSERT_TRUE(std::holds_alternative<SpreadingLaw>(config.heat->law));
    EXPECT_EQ(std::get<SpreadingLaw>(config.heat->law).spreading_factor, spreading_factor);

    // What `tdem check` prints.
    const std::string description = describeCase(config);
    EXPECT_NE(description.find("test-spreading"), std::string::npos) << description;
    EXPECT_NE(description.find("spreading_factor [-]:"), std::string::npos) << description;
    EXPECT_NE(description.find("0.35"), std::string::npos) << description;
    EXPECT_NE(description.find("hertz, a = sqrt(R* delta) (the law's default)"), std::string::npos)
        << description;

    RunOptions options;
    options.output_dir = dir / "out";
    options.quiet = true;
    options.threads = 1;
    runCase(config, options);
    const Json summary = readJsonFile(dir / "out" / "heat" / "summary.json");
    EXPECT_EQ(summary.number("contacts"), 1.0);
    // The overlaps come back from positions of ~6e-3 m: an ulp there is ~1e-12 of an overlap.
    EXPECT_NEAR(summary.number("steady_heat_flow_bottom"), chainHeatFlow(),
                1e-10 * chainHeatFlow());
    EXPECT_NEAR(summary.number("steady_heat_flow_top"), -chainHeatFlow(), 1e-10 * chainHeatFlow());
}

TEST(ExtraLaw, TheDocsCheckAsksForItsRows) {
    const std::string docs =
        test::readText(std::filesystem::path(TDEM_SOURCE_DIR) / "docs" / "case-file.md");
    const ConductanceLaw law(std::in_place_type<SpreadingLaw>);
    EXPECT_EQ(test::missingFromDocs(docs, law).size(), 2u); // its row and its parameter's
    EXPECT_TRUE(test::missingFromDocs(docs + test::readText(TDEM_EXTRA_LAW_DOCS), law).empty());
}

} // namespace
} // namespace tdem
