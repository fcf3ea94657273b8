#include "tdem/thermal/ConductanceLaw.hpp"

#include "tdem/thermal/ContactRadius.hpp"

#include <algorithm>
#include <array>
#include <gtest/gtest.h>
#include <numbers>
#include <string>
#include <vector>

namespace tdem {
namespace {

static_assert(ConductanceLawType<KianiJalali>);
static_assert(ConductanceLawType<BatchelorOBrien>);
static_assert(ConductanceLawType<ArgentoBouvard>);
static_assert(ConductanceLawType<Ott>);

// A law with everything the concept asks for; each struct below lacks one part and is refused.
struct Complete {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view description = "a test law";
    static constexpr std::string_view reference = "none";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    double c = 1.0;
    static constexpr std::array parameters{LawParameter<Complete>{
        "c", "-", "constant", &Complete::c, [](double v) noexcept { return v > 0.0; }, "> 0"}};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(ConductanceLawType<Complete>);

struct Keyless {
    static constexpr std::string_view description = "a test law";
    static constexpr std::string_view reference = "none";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    static constexpr std::array<LawParameter<Keyless>, 0> parameters{};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<Keyless>);

struct Undescribed {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view reference = "none";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    static constexpr std::array<LawParameter<Undescribed>, 0> parameters{};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<Undescribed>);

struct Unreferenced {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view description = "a test law";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    static constexpr std::array<LawParameter<Unreferenced>, 0> parameters{};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<Unreferenced>);

// Without the contact radius its paper uses, a law would run with another's.
struct RadiusUnstated {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view description = "a test law";
    static constexpr std::string_view reference = "none";
    static constexpr std::array<LawParameter<RadiusUnstated>, 0> parameters{};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<RadiusUnstated>);

// Parameters must be a list of LawParameter of the law itself, not some other list.
struct UnlistedParameters {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view description = "a test law";
    static constexpr std::string_view reference = "none";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    static constexpr std::array<std::string_view, 1> parameters{"c"};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<UnlistedParameters>);

// A default that the law's own check refuses.
struct InvalidDefault {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view description = "a test law";
    static constexpr std::string_view reference = "none";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    double c = -1.0;
    static constexpr std::array parameters{
        LawParameter<InvalidDefault>{"c", "-", "constant", &InvalidDefault::c,
                                     [](double v) noexcept { return v > 0.0; }, "> 0"}};
    double halfResistance(double, double) const noexcept { return 0.0; }
};
static_assert(!ConductanceLawType<InvalidDefault>);

// The call may throw.
struct Throwing {
    static constexpr std::string_view key = "x";
    static constexpr std::string_view description = "a test law";
    static constexpr std::string_view reference = "none";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;
    static constexpr std::array<LawParameter<Throwing>, 0> parameters{};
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

TEST(ConductanceLaw, ParametersAreFoundByKeyAcrossTheRegistry) {
    EXPECT_EQ(conductanceParameterKeys(), (std::vector<std::string_view>{"lambda", "beta"}));
    EXPECT_EQ(lawsWithParameter("beta"), (std::vector<std::string_view>{"argento-bouvard", "ott"}));
    EXPECT_EQ(lawsWithParameter("lambda"), (std::vector<std::string_view>{"kiani-jalali"}));
    EXPECT_TRUE(lawsWithParameter("gamma").empty());

    ConductanceLaw law = parseConductanceLaw("ott");
    EXPECT_EQ(conductanceLawParameter(law, "beta")->value, 0.952);
    EXPECT_FALSE(conductanceLawParameter(law, "lambda"));
    EXPECT_TRUE(setConductanceLawParameter(law, "beta", 1.5));
    EXPECT_EQ(std::get<Ott>(law).beta, 1.5);
    EXPECT_FALSE(setConductanceLawParameter(law, "lambda", -1.0));
    EXPECT_EQ(std::get<Ott>(law).beta, 1.5);
    const ConductanceParameter beta = *conductanceLawParameter(law, "beta");
    EXPECT_TRUE(beta.valid(0.1));
    EXPECT_FALSE(beta.valid(0.0));
    EXPECT_EQ(beta.requirement, "> 0");
}

TEST(ConductanceLaw, DescriptionNamesTheLawItsParametersAndReference) {
    const std::string text = describeConductanceLaw(KianiJalali{-0.7});
    EXPECT_NE(text.find("conductance law:"), std::string::npos) << text;
    EXPECT_NE(text.find("kiani-jalali: Kiani-Oshtorjani & Jalali pipe model"), std::string::npos)
        << text;
    EXPECT_NE(text.find("  lambda [-]:"), std::string::npos) << text;
    EXPECT_NE(text.find("-0.7 (must be < 0): Legendre-series constant"), std::string::npos) << text;
    EXPECT_NE(text.find("doi:10.1016/j.ijheatmasstransfer.2019.118753"), std::string::npos) << text;
    // One line per item: law, parameter, reference.
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
    const std::string bob = describeConductanceLaw(BatchelorOBrien{});
    EXPECT_EQ(std::count(bob.begin(), bob.end(), '\n'), 2);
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
