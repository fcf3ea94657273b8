// The case file's [gas] section: named gases and their keys, the written form read back, bad
// values refused with the key, the expected range and the named gas's default.
#include "../ErrorMessage.hpp"
#include "tdem/io/CaseFile.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>

namespace tdem {
namespace {

TEST(GasSection, AbsentIsVacuumAndANameGivesItsProperties) {
    EXPECT_FALSE(parseCaseString("").gas.has_value());
    EXPECT_FALSE(parseCaseString("[heat]\n").gas.has_value());
    const CaseConfig air = parseCaseString("[gas]\n");
    ASSERT_TRUE(air.gas.has_value());
    EXPECT_EQ(air.gas->name, "air");
    // The values of docs/case-file.md, written out here independently of GasGap.cpp.
    EXPECT_EQ(air.gas->properties.conductivity, 0.0263);
    EXPECT_EQ(air.gas->properties.pressure, 101325.0);
    EXPECT_EQ(air.gas->properties.temperature, 300.0);
    EXPECT_EQ(air.gas->properties.molecular_diameter, 3.7e-10);
    EXPECT_EQ(air.gas->properties.accommodation, 0.9);
    EXPECT_EQ(air.gas->properties.heat_capacity_ratio, 1.4);
    EXPECT_EQ(air.gas->properties.prandtl, 0.71);
    EXPECT_EQ(air.gas->properties.cutoff, 0.5);
    const CaseConfig helium = parseCaseString("[gas]\nname = \"helium\"\npressure = 2000\n");
    EXPECT_EQ(helium.gas->name, "helium");
    EXPECT_EQ(helium.gas->properties.conductivity, 0.155);
    EXPECT_EQ(helium.gas->properties.molecular_diameter, 2.2e-10);
    EXPECT_EQ(helium.gas->properties.accommodation, 0.4);
    EXPECT_EQ(helium.gas->properties.heat_capacity_ratio, 5.0 / 3.0);
    EXPECT_EQ(helium.gas->properties.prandtl, 0.67);
    EXPECT_EQ(helium.gas->properties.pressure, 2000.0); // the key over the name's value
}

TEST(GasSection, TheTopLevelShorthandIsTheNamedSection) {
    for (const char* name : {"air", "helium"}) {
        const CaseConfig shorthand = parseCaseString(fmt::format("gas = \"{}\"\n", name));
        const CaseConfig table = parseCaseString(fmt::format("[gas]\nname = \"{}\"\n", name));
        ASSERT_TRUE(shorthand.gas.has_value());
        EXPECT_EQ(shorthand.gas->name, name);
        EXPECT_EQ(toToml(shorthand), toToml(table)); // every property the name's
    }
    // With heat in the contact pass too (the coupled DEM pass conducts across gaps).
    const CaseConfig coupled = parseCaseString("gas = \"air\"\n[heat]\ncoupled = true\n");
    EXPECT_TRUE(coupled.gas.has_value());
    EXPECT_TRUE(coupled.heat->coupled);
}

TEST(GasSection, WrittenFormReadsBackExactly) {
    const CaseConfig c = parseCaseString(
        "[heat]\nsolver = \"steady\"\n[gas]\nname = \"helium\"\npressure = 0.30000000000000004\n"
        "cutoff = 0.25\naccommodation = 1\n");
    const std::string printed = toToml(c);
    test::expectContains(printed, "[gas]\nname = \"helium\"\n");
    const CaseConfig again = parseCaseString(printed);
    ASSERT_TRUE(again.gas.has_value());
    EXPECT_EQ(again.gas->name, "helium");
    EXPECT_EQ(again.gas->properties.pressure, 0.30000000000000004);
    EXPECT_EQ(again.gas->properties.cutoff, 0.25);
    EXPECT_EQ(again.gas->properties.accommodation, 1.0);
    EXPECT_EQ(again.gas->properties.heat_capacity_ratio, 5.0 / 3.0);
    EXPECT_EQ(toToml(again), printed);
    EXPECT_EQ(toToml(parseCaseString("")).find("[gas]"), std::string::npos);
}

TEST(GasSection, BadValuesAreRefusedWithTheKeyAndTheRange) {
    struct Row {
        const char* text;
        std::vector<std::string> expected;
    };
    for (const Row& row : std::vector<Row>{
             {"[gas]\nname = \"argon\"\n", {"gas.name", "\"argon\"", "\"air\", \"helium\""}},
             {"[gas]\npressure = 0\n", {"case.toml:2", "gas.pressure", "> 0 [Pa]", "got 0"}},
             {"[gas]\nconductivity = -0.1\n", {"gas.conductivity", "> 0 [W/(m K)]"}},
             {"[gas]\nname = \"helium\"\naccommodation = 1.5\n",
              {"gas.accommodation", "in (0, 1]", "\"helium\": 0.4", "got 1.5"}},
             {"[gas]\nheat_capacity_ratio = 1\n", {"gas.heat_capacity_ratio", "in (1, 2)"}},
             {"[gas]\ncutoff = 2\n", {"gas.cutoff", "in (0, 1]"}},
             {"[gas]\npresure = 10\n", {"gas.presure", "did you mean 'pressure'"}},
             {"[gas]\ntemperature = \"hot\"\n", {"gas.temperature", "expected a number"}},
             {"gas = \"argon\"\n", {"case.toml:1", "gas", "\"air\", \"helium\"", "\"argon\""}},
             {"gas = 1.5\n", {"case.toml:1", "gas", "a [gas] table"}},
             {"gas = \"air\"\n[gas]\npressure = 10\n",
              {"case.toml", "give the gas once", "not both"}},
         }) {
        const std::string message =
            test::messageOf([&] { parseCaseString(row.text, "case.toml"); });
        for (const std::string& part : row.expected) {
            test::expectContains(message, part);
        }
    }
}

} // namespace
} // namespace tdem
