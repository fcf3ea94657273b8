#include "../ErrorMessage.hpp"
#include "TestFiles.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/Json.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>

namespace tdem {
namespace {

TEST(Json, WritesCompactAndIndentedText) {
    Json summary;
    summary["particles"] = 7500;
    summary["pressure"] = 0.1;
    summary["model"] = "kiani-jalali";
    summary["ok"] = true;
    summary["none"] = nullptr;
    summary["list"] = Json::numbers({1.0, 2.5});
    summary["empty"] = Json::object();
    summary["particles"] = 500; // replacing keeps the member's place
    EXPECT_EQ(summary.dump(0), "{\"particles\":500,\"pressure\":0.10000000000000001,\"model\":"
                               "\"kiani-jalali\",\"ok\":true,\"none\":null,\"list\":[1.0,2.5],"
                               "\"empty\":{}}");
    Json small;
    small["a"].push(1);
    EXPECT_EQ(small.dump(2), "{\n  \"a\": [\n    1\n  ]\n}");
}

TEST(Json, EscapesStringsAndWritesNonFiniteAsNull) {
    EXPECT_EQ(jsonQuote("a\"b\\c\nd\te\x01 µ"), "\"a\\\"b\\\\c\\nd\\te\\u0001 µ\"");
    Json values = Json::numbers({std::nan(""), std::numeric_limits<double>::infinity()});
    EXPECT_EQ(values.dump(0), "[null,null]");
    Json number = 3.0;
    EXPECT_THROW(number["x"], Error);
    EXPECT_THROW(number.push(1), Error);
}

TEST(Json, OutputParsesWithPythonsJsonModuleToTheSameValues) {
    if (!test::havePython()) {
        GTEST_SKIP() << "/usr/bin/python3 not found";
    }
    test::TempDir dir("json");
    Json summary;
    summary["particles"] = 7500;
    summary["gamma"] = 0.1 + 0.2;              // needs all 17 digits
    summary["tiny"] = 4.9406564584124654e-324; // the smallest subnormal
    summary["huge"] = -1.7976931348623157e308;
    summary["name"] = "p 16 bar \"quoted\"\n\\ µ";
    summary["bad"] = std::nan("");
    Json stage;
    stage["pressure"] = 1.6e6;
    summary["stages"].push(stage);
    summary["stages"].push(Json::array());
    writeJsonFile(dir / "summary.json", summary);
    // Python re-prints each value with repr(), the shortest exact form: compare with C++'s.
    const auto output = test::runPython(dir.path(), R"(
import json, sys
d = json.load(open(sys.argv[1]))
assert d["bad"] is None and isinstance(d["particles"], int)
print(d["particles"], repr(d["gamma"]), repr(d["tiny"]), repr(d["huge"]))
print(json.dumps(d["name"]))
print(repr(d["stages"][0]["pressure"]), d["stages"][1] == [])
)",
                                        dir / "summary.json");
    ASSERT_TRUE(output);
    EXPECT_EQ(*output, "7500 0.30000000000000004 5e-324 -1.7976931348623157e+308\n"
                       "\"p 16 bar \\\"quoted\\\"\\n\\\\ \\u00b5\"\n"
                       "1600000.0 True\n");
}

TEST(Json, ReadsBackWhatItWroteToTheSameText) {
    test::TempDir dir("json-read");
    Json summary;
    summary["particles"] = 7500;
    summary["gamma"] = 0.1 + 0.2;
    summary["tiny"] = 4.9406564584124654e-324;
    summary["integral"] = 1.6e6; // a float that reads back as a float, not an integer
    summary["name"] = "p 16 bar \"quoted\"\n\\ \u00b5";
    summary["bad"] = std::nan("");
    summary["ok"] = false;
    summary["beds"].push(Json::numbers({1.0, 2.5}));
    summary["beds"].push(Json::object());
    writeJsonFile(dir / "summary.json", summary);
    const Json back = readJsonFile(dir / "summary.json");
    EXPECT_EQ(back.dump(), summary.dump());
    EXPECT_EQ(back.number("particles"), 7500.0);
    EXPECT_EQ(back.number("gamma"), 0.1 + 0.2);
    EXPECT_TRUE(std::isnan(back.number("bad")));
    EXPECT_TRUE(std::isnan(back.number("missing")));
    EXPECT_EQ(back.find("beds")->elements().size(), 2u);
    EXPECT_EQ(back.find("nope"), nullptr);
    EXPECT_THROW(back.find("name")->number(), Error);
    EXPECT_THROW(back.find("name")->elements(), Error);
}

TEST(Json, MalformedTextNamesTheFileAndLine) {
    test::TempDir dir("json-bad");
    std::ofstream(dir / "summary.json") << "{\n  \"a\": 1,\n  \"b\": [1, 2\n}\n";
    const std::string message = test::messageOf([&] { (void)readJsonFile(dir / "summary.json"); });
    test::expectContains(message, (dir / "summary.json").string() + ":4: not valid JSON");
    test::expectContains(test::messageOf([&] { (void)readJsonFile(dir / "absent.json"); }),
                         "absent.json: cannot open");
}

TEST(CsvTable, WritesHeaderAndExactRows) {
    test::TempDir dir("csv");
    CsvTable plate({"time", "plate_z", "force", "pressure"});
    plate.addRow({0.0, 0.1, 0.0, 0.0});
    plate.addRow(std::vector<double>{1e-4, 0.1 - 4e-7, 1.0 / 3.0, 2.5e6});
    EXPECT_EQ(plate.rows(), 2u);
    EXPECT_EQ(plate.at(1, 2), 1.0 / 3.0);
    EXPECT_THROW(plate.addRow({1.0, 2.0}), Error);
    plate.write(dir / "plate.csv");
    EXPECT_EQ(test::readText(dir / "plate.csv"),
              "time,plate_z,force,pressure\n0,0.10000000000000001,0,0\n"
              "0.0001,0.099999600000000008,0.33333333333333331,2500000\n");
    const CsvTable again = readCsvTable(dir / "plate.csv");
    EXPECT_EQ(again.columns(), plate.columns());
    ASSERT_EQ(again.rows(), 2u);
    for (std::size_t r = 0; r < 2; ++r) {
        for (std::size_t c = 0; c < 4; ++c) {
            EXPECT_EQ(again.at(r, c), plate.at(r, c)); // exact: 17 digits
        }
    }
    EXPECT_EQ(again.column("force"), 2u);
    EXPECT_FALSE(again.column("torque"));
    EXPECT_THROW(CsvTable({"a,b"}), Error);
    EXPECT_THROW(CsvTable(std::vector<std::string>{}), Error);
}

TEST(CsvTable, BadTablesNameLineAndColumn) {
    try {
        parseCsvTable("time,force\n0,1\n0.1,x\n", "plate.csv");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.context().line, 3);
        EXPECT_NE(std::string(e.what()).find("'force': column 2: expected a number, got 'x'"),
                  std::string::npos)
            << e.what();
    }
    try {
        parseCsvTable("time,force\n0,1,2\n", "plate.csv");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.context().line, 2);
    }
    EXPECT_THROW(parseCsvTable("\n", "empty.csv"), Error);
}

} // namespace
} // namespace tdem
