#include "tdem/thermal/ConductanceLaw.hpp"

#include "tdem/thermal/ContactRadius.hpp"

#include <gtest/gtest.h>
#include <numbers>
#include <string>

namespace tdem {
namespace {

static_assert(ConductanceLawType<KianiJalali>);
static_assert(ConductanceLawType<BatchelorOBrien>);
static_assert(ConductanceLawType<ArgentoBouvard>);
static_assert(ConductanceLawType<Ott>);

// Not a law: no key.
struct Keyless {
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<Keyless>);
// Not a law: the call may throw.
struct Throwing {
    static constexpr std::string_view key = "x";
    double halfResistance(double, double) const { return 0.0; }
};
static_assert(!ConductanceLawType<Throwing>);

TEST(ConductanceLaw, RegistryNamesAndDefault) {
    ASSERT_EQ(conductance_law_names.size(), 4u);
    EXPECT_EQ(conductance_law_names[0], "kiani-jalali");
    EXPECT_EQ(conductance_law_names[1], "batchelor-obrien");
    EXPECT_EQ(conductance_law_names[2], "argento-bouvard");
    EXPECT_EQ(conductance_law_names[3], "ott");
    EXPECT_EQ(conductanceLawName(ConductanceLaw{}), "kiani-jalali");
    for (const auto name : conductance_law_names) {
        EXPECT_EQ(conductanceLawName(parseConductanceLaw(name)), name);
    }
}

TEST(ConductanceLaw, UnknownNameListsTheValidOnes) {
    try {
        parseConductanceLaw("bob", ErrorContext{"case.toml", 12, "heat.model"});
        FAIL() << "no exception";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("case.toml:12"), std::string::npos) << message;
        EXPECT_NE(message.find("heat.model"), std::string::npos) << message;
        EXPECT_NE(message.find("\"bob\""), std::string::npos) << message;
        for (const auto name : conductance_law_names) {
            EXPECT_NE(message.find(name), std::string::npos) << message;
        }
    }
}

TEST(ConductanceLaw, HalfResistancesMatchSpecTable) {
    // kappa = 205 W/(m K), a = 1e-4 m; values by hand from the table of docs/models.md,
    // "Conductance laws".
    const double kappa = 205.0;
    const double a = 1e-4;
    EXPECT_DOUBLE_EQ(KianiJalali{}.halfResistance(kappa, a), 0.6846 / (2.0 * 205.0 * 1e-4));
    EXPECT_NEAR(KianiJalali{}.halfResistance(kappa, a), 16.69756, 1e-5);     // 0.6846 / 0.041
    EXPECT_NEAR(BatchelorOBrien{}.halfResistance(kappa, a), 12.19512, 1e-5); // 1 / 0.082
    EXPECT_NEAR(ArgentoBouvard{}.halfResistance(kappa, a), 13.95905, 1e-5);  // 0.899 / 0.0644026
    EXPECT_NEAR(Ott{}.halfResistance(kappa, a), 14.78200, 1e-5);             // 0.952 / 0.0644026
    // Parameters are named and adjustable.
    EXPECT_DOUBLE_EQ(KianiJalali{-0.5}.halfResistance(kappa, a), 0.5 / 0.041);
    EXPECT_DOUBLE_EQ(Ott{1.0}.halfResistance(kappa, a), 1.0 / (std::numbers::pi * 0.0205));
}

TEST(ContactRadius, NamesFactorsAndErrors) {
    EXPECT_EQ(parseContactRadiusModel("geometric"), ContactRadiusModel::geometric);
    EXPECT_EQ(parseContactRadiusModel("hertz"), ContactRadiusModel::hertz);
    EXPECT_EQ(contactRadiusFactor(ContactRadiusModel::geometric), 2.0);
    EXPECT_EQ(contactRadiusFactor(ContactRadiusModel::hertz), 1.0);
    EXPECT_EQ(contactRadiusModelName(ContactRadiusModel::hertz), "hertz");
    try {
        parseContactRadiusModel("chord");
        FAIL() << "no exception";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("geometric"), std::string::npos);
        EXPECT_NE(message.find("hertz"), std::string::npos);
    }
}

} // namespace
} // namespace tdem
