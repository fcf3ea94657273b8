// Every law of the registry, by type: it reads from a case file with its parameters, prints back
// the same through toToml, is documented with each parameter in docs/case-file.md, refuses a
// value its check refuses naming the key, has its keys refused under another law, and conducts
// what its reference (LawReferences.hpp) says for two unequal spheres and for a sphere on a wall.
// A law added to the variant runs all of this without an edit here; the registry's own build runs
// it with an extra law too (tests/CMakeLists.txt).
#include "../../unit/ErrorMessage.hpp"
#include "../../unit/io/TestFiles.hpp"
#include "LawRegistryChecks.hpp"
#include "ThermalBeds.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/workflow/HeatStage.hpp"
#include "tdem/workflow/Pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <variant>

namespace tdem {
namespace {

template <class Variant>
struct TypesOf;
template <class... Laws>
struct TypesOf<std::variant<Laws...>> {
    using type = testing::Types<Laws...>;
};

struct LawName {
    template <class Law>
    static std::string GetName(int) {
        std::string name(Law::key);
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    }
};

template <class Law>
class LawRegistry : public testing::Test {
protected:
    static ConductanceLaw defaults() { return ConductanceLaw(std::in_place_type<Law>); }
};
TYPED_TEST_SUITE(LawRegistry, TypesOf<ConductanceLaw>::type, LawName);

/// docs/case-file.md, and in the registry's own build the rows its extra law would add to it.
std::string caseFileDocs() {
    std::string docs =
        test::readText(std::filesystem::path(TDEM_SOURCE_DIR) / "docs" / "case-file.md");
#ifdef TDEM_EXTRA_LAW_DOCS
    docs += test::readText(TDEM_EXTRA_LAW_DOCS);
#endif
    return docs;
}

void expectSameLaw(const ConductanceLaw& got, const ConductanceLaw& expected) {
    ASSERT_EQ(conductanceLawName(got), conductanceLawName(expected));
    const ConductanceLawInfo want = conductanceLawInfo(expected);
    for (const ConductanceParameter& p : conductanceLawInfo(got).parameters) {
        EXPECT_EQ(p.value, conductanceLawParameter(expected, p.key)->value) << p.key;
    }
    EXPECT_EQ(conductanceLawInfo(got).parameters.size(), want.parameters.size());
}

TYPED_TEST(LawRegistry, ReadsFromACaseFileWithItsParameters) {
    const ConductanceLaw law = test::withOtherParameters(this->defaults());
    const CaseConfig c = parseCaseString(test::heatSectionFor(law));
    ASSERT_TRUE(std::holds_alternative<TypeParam>(c.heat->law));
    expectSameLaw(c.heat->law, law);
    // The name alone gives the defaults the header declares.
    const CaseConfig plain =
        parseCaseString(fmt::format("[heat]\nmodel = \"{}\"\n", TypeParam::key));
    expectSameLaw(plain.heat->law, this->defaults());
}

TYPED_TEST(LawRegistry, PrintsBackTheSameThroughToToml) {
    const CaseConfig c =
        parseCaseString(test::heatSectionFor(test::withOtherParameters(this->defaults())));
    const std::string printed = toToml(c);
    const CaseConfig again = parseCaseString(printed);
    expectSameLaw(again.heat->law, c.heat->law);
    EXPECT_EQ(toToml(again), printed);
}

TYPED_TEST(LawRegistry, IsDocumentedWithEachParameter) {
    for (const std::string& missing : test::missingFromDocs(caseFileDocs(), this->defaults())) {
        ADD_FAILURE() << "docs/case-file.md lacks " << missing;
    }
}

TYPED_TEST(LawRegistry, RefusesAValueItsCheckRefusesNamingTheKey) {
    for (const ConductanceParameter& p : conductanceLawInfo(this->defaults()).parameters) {
        const std::optional<double> bad = test::invalidValue(p);
        ASSERT_TRUE(bad) << p.key << ": no simple value its check refuses";
        const std::string message = test::messageOf([&] {
            parseCaseString(
                fmt::format("[heat]\nmodel = \"{}\"\n{} = {:.17g}\n", TypeParam::key, p.key, *bad));
        });
        test::expectContains(message, fmt::format(":3: 'heat.{}'", p.key));
        test::expectContains(message, fmt::format("{} must be {}", p.key, p.requirement));
    }
}

TYPED_TEST(LawRegistry, ItsParametersAreRefusedUnderALawWithoutThem) {
    for (const ConductanceParameter& p : conductanceLawInfo(this->defaults()).parameters) {
        for (const std::string_view other : conductance_law_names) {
            if (conductanceLawParameter(parseConductanceLaw(other), p.key)) {
                continue;
            }
            const std::string message = test::messageOf([&] {
                parseCaseString(
                    fmt::format("[heat]\nmodel = \"{}\"\n\n{} = {:.17g}\n", other, p.key, p.value));
            });
            test::expectContains(message, fmt::format(":4: 'heat.{}'", p.key));
            test::expectContains(message, fmt::format("\"{}\"", TypeParam::key));
        }
    }
}

// Unequal spheres of unequal materials (both half-resistances differ), and the larger one on a
// wall: a = sqrt(f R* delta), k = 1 / (r(kappa_1, a) + r(kappa_2, a)) for the pair and
// 1 / r(kappa_1, a) with R* = R_1 for the wall (docs/models.md, "The conductance network").
struct RegistryPairOnAWall {
    static constexpr double r1 = 0.002;
    static constexpr double r2 = 0.0015;
    static constexpr double overlap = 2e-6;
    static constexpr double wall_overlap = 3e-6;
    test::Bed bed;

    explicit RegistryPairOnAWall(const ConductanceSettings& settings) {
        bed.materials = {test::material(205.0, 900.0), test::material(40.0, 450.0, 7800.0)};
        bed.particles.add({0.0, 0.0, r1 - wall_overlap}, r1, 0, 500.0);
        bed.particles.add({r1 + r2 - overlap, 0.0, r1 - wall_overlap}, r2, 1, 300.0);
        bed.walls.walls.push_back({"bottom", test::plane(0.0, 1.0), 0, {}});
        bed.conditions = {WallThermalCondition::fixed(400.0)};
        bed.build(settings);
    }

    /// The network's two links against the reference's formula at a = sqrt(f R* delta).
    template <class Law>
    void expectConductances(const Law& law, double f) const {
        using Reference = test::TwoSphereReference<Law>;
        ASSERT_EQ(bed.graph.pairCount(), 1u);
        const double a = std::sqrt(f * r1 * r2 / (r1 + r2) * overlap);
        const double pair = 1.0 / (Reference::halfResistance(law, 205.0, a) +
                                   Reference::halfResistance(law, 40.0, a));
        // The overlap is recomputed from positions of ~4e-3 m: an ulp there is ~2e-13 of
        // sqrt(overlap).
        EXPECT_NEAR(bed.graph.pairConductance()[0], pair, 1e-12 * pair) << "f = " << f;
        const double a_wall = std::sqrt(f * r1 * wall_overlap);
        const double wall = 1.0 / Reference::halfResistance(law, 205.0, a_wall);
        ASSERT_EQ(bed.graph.wallLinkCount(), 1u);
        EXPECT_NEAR(bed.graph.wallLinkConductance()[0], wall, 1e-12 * wall) << "f = " << f;
    }
};

TYPED_TEST(LawRegistry, ConductsWhatItsReferenceSaysForTwoSpheresAndAWall) {
    for (const ConductanceLaw& law :
         {this->defaults(), test::withOtherParameters(this->defaults())}) {
        for (const auto model : {ContactRadiusModel::geometric, ContactRadiusModel::hertz}) {
            const double f = model == ContactRadiusModel::geometric ? 2.0 : 1.0;
            RegistryPairOnAWall(ConductanceSettings{law, model})
                .expectConductances(std::get<TypeParam>(law), f);
        }
    }
}

// A case that names the law and no contact_radius runs with the radius the law's paper uses
// (LawReferences.hpp records it apart from the header), through the settings the heat stage
// makes; `tdem check` says so and the written case records it. A key, either one, wins.
TYPED_TEST(LawRegistry, RunsWithItsPapersContactRadiusUnlessTheCaseNamesOne) {
    const double paper_f = test::TwoSphereReference<TypeParam>::paper_radius_factor;
    const auto name_of = [](double f) { return f == 2.0 ? "geometric" : "hertz"; };
    const auto formula_of = [](double f) {
        return f == 2.0 ? "sqrt(2 R* delta)" : "sqrt(R* delta)";
    };
    const std::string section = fmt::format("[heat]\nmodel = \"{}\"\n", TypeParam::key);

    const CaseConfig plain = parseCaseString(section);
    RegistryPairOnAWall(heatSettings(*plain.heat).conductance)
        .expectConductances(TypeParam{}, paper_f);
    test::expectContains(describeCase(plain),
                         fmt::format("contact radius:{:20}{}, a = {} (the law's default)\n", "",
                                     name_of(paper_f), formula_of(paper_f)));
    test::expectContains(toToml(plain), fmt::format("contact_radius = \"{}\"", name_of(paper_f)));

    for (const double f : {2.0, 1.0}) {
        const CaseConfig named =
            parseCaseString(section + fmt::format("contact_radius = \"{}\"\n", name_of(f)));
        RegistryPairOnAWall(heatSettings(*named.heat).conductance)
            .expectConductances(TypeParam{}, f);
        test::expectContains(describeCase(named), fmt::format("{}, a = {} (heat.contact_radius",
                                                              name_of(f), formula_of(f)));
    }
}

} // namespace
} // namespace tdem
