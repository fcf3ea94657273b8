// container.plate_z = "bed_top" with bed_top_pressure, and compress.approach_speed: read,
// written back, refused when wrong.
#include "CaseFileError.hpp"
#include "tdem/config/CaseConfig.hpp"
#include "tdem/io/CaseFile.hpp"

#include <gtest/gtest.h>
#include <string>

namespace tdem {
namespace {

TEST(PlateKeysCase, BedTopSeatsThePlateByAShortCompression) {
    const CaseConfig c =
        parseCaseString("[container]\nplate_z = \"bed_top\"\nbed_top_pressure = 500\n[heat]\n");
    EXPECT_TRUE(c.container.plate_on_bed);
    EXPECT_FALSE(c.container.plate_z);
    EXPECT_EQ(c.container.bed_top_pressure, 500.0);
    const CompressConfig seat = bedTopCompression(c.container);
    EXPECT_EQ(seat.target_pressures, std::vector<double>{500.0});
    EXPECT_EQ(seat.plate_speed, CompressConfig{}.plate_speed);
    EXPECT_TRUE(seat.stop_at_targets);
    EXPECT_GT(seat.relax_time, 0.0);
    const std::string printed = toToml(c);
    EXPECT_NE(printed.find("plate_z = \"bed_top\"\nbed_top_pressure = 500.0\n"), std::string::npos)
        << printed;
    const CaseConfig again = parseCaseString(printed);
    EXPECT_TRUE(again.container.plate_on_bed);
    EXPECT_EQ(toToml(again), printed);
    EXPECT_EQ(parseCaseString("").container.bed_top_pressure, 1000.0);
}

TEST(PlateKeysCase, BedTopIsRefusedWhereItCannotWork) {
    test::expectContains(test::caseFileError("[container]\nplate_z = \"top\"\n"),
                         "'container.plate_z': unknown value \"top\"; expected one of \"bed_top\"");
    test::expectContains(test::caseFileError("[container]\nplate_z = \"bed_top\"\n[compress]\n"),
                         "the [compress] section already starts the plate on the bed");
    test::expectContains(test::caseFileError("[container]\nbed_top_pressure = 100.0\n"),
                         "'container.bed_top_pressure': 'bed_top_pressure' is the load that "
                         "seats the plate of plate_z = \"bed_top\"");
    test::expectContains(
        test::caseFileError("[container]\nplate_z = \"bed_top\"\nbed_top_pressure = 0.0\n"),
        "'container.bed_top_pressure': expected a pressure > 0 [Pa], got 0");
    test::expectContains(
        test::caseFileError("[container]\ntype = \"none\"\nplate_z = \"bed_top\"\n[particles]\n"
                            "file = \"b.csv\"\n"),
        "plate_z = \"bed_top\" lowers the cylinder's plate");
}

TEST(PlateKeysCase, ApproachSpeedDefaultsToTenPlateSpeeds) {
    const CaseConfig c = parseCaseString("[compress]\nplate_speed = 0.002\n");
    EXPECT_FALSE(c.compress->approach_speed);
    EXPECT_EQ(approachSpeed(*c.compress), 0.02);
    EXPECT_NE(toToml(c).find("# approach_speed not set: 10 x plate_speed"), std::string::npos);
    const CaseConfig set = parseCaseString("[compress]\napproach_speed = 0.1\n");
    EXPECT_EQ(approachSpeed(*set.compress), 0.1);
    EXPECT_EQ(parseCaseString(toToml(set)).compress->approach_speed, 0.1);
    test::expectContains(test::caseFileError("[compress]\napproach_speed = 0.001\n"),
                         "'compress.approach_speed': expected a speed >= plate_speed = 0.004 "
                         "[m/s] (equal: no faster approach), got 0.001");
}

} // namespace
} // namespace tdem
