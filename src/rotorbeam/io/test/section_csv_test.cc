// Section properties from a CSV table (`blade.sections_file`): the same stations as the
// YAML `sections` of the same data, and every kind of bad table refused with the table's
// name, line and the key path.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>

#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

constexpr const char* kCase = R"(rotor: {omega: 10}
blade:
  axis:
    - {x: 0, y: 0, z: 0}
    - {x: 2, y: 0, z: 0}
  SECTIONS
  mesh: {elements: 4}
)";

constexpr const char* kSections = R"(sections:
    - {s: 0, I00: 3, I10: 0.01, I20: 0.2, I02: 0.02, EA: 1e8, EI_flap: 2e4, EI_lag: 3e5, GJ: 4e3, tension_center: [0.01, 0], shear_center: [0, -0.002], GA: [1e7, 2e7]}
    - {s: 1.2, I00: 2, I20: 0.1, I02: 0.01, EA: 8e7, EI_flap: 1e4, EI_lag: 2e5, GJ: 3e3, GA: [1e7, 2e7]}
    - {s: 1.2, I00: 1.5, I20: 0.1, I02: 0.01, EA: 6e7, EI_flap: 8e3, EI_lag: 1e5, GJ: 2e3, GA: [1e7, 2e7]}
    - {s: 2, I00: 1, I20: 0.05, I02: 0.005, EA: 5e7, EI_flap: 5e3, EI_lag: 8e4, GJ: 1e3, GA: [1e7, 2e7]})";

constexpr const char* kTable = R"(# a table: SI units, a jump at s = 1.2
s, I00, I10, I20, I02, EA, EI_flap, EI_lag, GJ, tension_center_xi, shear_center_eta, GA_xi, GA_eta
0, 3, 0.01, 0.2, 0.02, 1e8, 2e4, 3e5, 4e3, 0.01, -0.002, 1e7, 2e7

1.2, 2, , 0.1, 0.01, 8e7, 1e4, 2e5, 3e3, , , 1e7, 2e7
1.2, 1.5, , 0.1, 0.01, 6e7, 8e3, 1e5, 2e3, , , 1e7, 2e7
2, 1, , 0.05, 0.005, 5e7, 5e3, 8e4, 1e3, , , 1e7, 2e7
)";

std::string With(const std::string& sections) {
  std::string c = kCase;
  return c.replace(c.find("SECTIONS"), 8, sections);
}

class SectionTable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rotorbeam_csv_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The case in the temporary folder, reading the table `csv` from props.csv beside it.
  std::string Write(const std::string& csv) {
    std::ofstream(dir_ / "props.csv") << csv;
    const std::string path = (dir_ / "case.yaml").string();
    std::ofstream(path) << With("sections_file: props.csv");
    return path;
  }
  InputError ErrorOf(const std::string& csv) {
    try {
      ReadCaseFile(Write(csv));
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << csv;
    return InputError("", "", "");
  }

  std::filesystem::path dir_;
};

// Stations by radius: the axis starts at the hub centre, so R = 2 m.
TEST_F(SectionTable, TakesStationsByFractionOfTheRadius) {
  const Case yaml = ReadCaseString(With(kSections), "inline.yaml");
  std::string table = kTable;
  table.replace(table.find("s, I00"), 1, "r_R");
  for (const auto& [from, to] : {std::pair{"\n1.2, 2,", "\n0.6, 2,"},
                                 {"\n1.2, 1.5,", "\n0.6, 1.5,"}, {"\n2, 1,", "\n1, 1,"}}) {
    table.replace(table.find(from), std::string_view(from).size(), to);
  }
  const Case csv = ReadCaseFile(Write(table));
  ASSERT_EQ(csv.blade.sections.size(), yaml.blade.sections.size());
  for (size_t i = 0; i < yaml.blade.sections.size(); ++i) {
    EXPECT_NEAR(csv.blade.sections[i].s, yaml.blade.sections[i].s, 1e-15) << i;
  }
  const InputError e = ErrorOf(table.replace(table.find("\n1, 1,"), 6, "\n1.1, 1,"));
  EXPECT_EQ(e.key_path(), "blade.sections_file[3].r_R");
  EXPECT_EQ(e.line(), 7);
}

TEST_F(SectionTable, GivesTheStationsOfTheSameDataInYaml) {
  const Case yaml = ReadCaseString(With(kSections), "inline.yaml");
  const Case csv = ReadCaseFile(Write(kTable));
  ASSERT_EQ(csv.blade.sections.size(), yaml.blade.sections.size());
  for (size_t i = 0; i < yaml.blade.sections.size(); ++i) {
    const SectionStation &a = yaml.blade.sections[i], &b = csv.blade.sections[i];
    EXPECT_EQ(a.s, b.s);
    EXPECT_EQ(a.I00, b.I00);
    EXPECT_EQ(a.I10, b.I10);
    EXPECT_EQ(a.I20, b.I20);
    EXPECT_EQ(a.I02, b.I02);
    EXPECT_EQ(a.EA, b.EA);
    EXPECT_EQ(a.EI_flap, b.EI_flap);
    EXPECT_EQ(a.EI_lag, b.EI_lag);
    EXPECT_EQ(a.GJ, b.GJ);
    EXPECT_EQ(a.tension_center, b.tension_center);
    EXPECT_EQ(a.shear_center, b.shear_center);
    EXPECT_EQ(a.GA, b.GA);
  }
}

TEST_F(SectionTable, BadTablesNameTheTableTheLineAndTheKey) {
  struct Bad {
    std::string csv, expected;
    int line;
  };
  const Bad bad[] = {
      {"s, I00, EA, EI_flap, EI_lag, GJ, mass\n0, 1, 1, 1, 1, 1, 1\n", "unknown column 'mass'", 1},
      {"s, I00, EA, EI_flap, EI_lag, GJ, GJ\n", "column 'GJ' given twice", 1},
      {"# only\n# comments\n", "expected a header row", 0},
      {"s, I00, EA, EI_flap, EI_lag, GJ\n0, 1, 1, 1, 1\n", "expected 6 fields", 2},
      {"s, I00, EA, EI_flap, EI_lag, GJ\n0, 1, 1, 1, one, 1\n", "blade.sections_file.EI_lag", 2},
      {"s, I00, EA, EI_flap, EI_lag, GJ\n0, 1, 1, 1, 1, 1\n\n2, 1, 1, 1, 1, -1\n",
       "blade.sections_file[1].GJ", 4},
      {"s, I00, EA, EI_flap, EI_lag\n0, 1, 1, 1, 1\n2, 1, 1, 1, 1\n", "missing required key 'GJ'",
       2},
      {"s, I00, EA, EI_flap, EI_lag, GJ\n0, 1, 1, 1, 1, nan\n2, 1, 1, 1, 1, 1\n",
       "blade.sections_file[0].GJ", 2},
  };
  for (const Bad& b : bad) {
    const InputError e = ErrorOf(b.csv);
    const std::string what = e.what();
    EXPECT_NE(what.find(b.expected), std::string::npos) << what;
    EXPECT_NE(e.file().find("props.csv"), std::string::npos) << what;
    if (b.line > 0) {
      EXPECT_EQ(e.line(), b.line) << what;
    }
  }
}

TEST_F(SectionTable, AMissingTableAndBothKindsOfSectionsAreErrors) {
  const std::string path = (dir_ / "case.yaml").string();
  std::ofstream(path) << With("sections_file: nowhere.csv");
  try {
    ReadCaseFile(path);
    ADD_FAILURE() << "no error for a missing table";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "blade.sections_file");
  }
  std::ofstream(dir_ / "props.csv") << kTable;
  std::ofstream(path) << With(std::string("sections_file: props.csv\n  ") + kSections);
  try {
    ReadCaseFile(path);
    ADD_FAILURE() << "no error for sections and sections_file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos);
  }
}

TEST_F(SectionTable, NonPhysicalMagnitudesAreErrorsWithTheTablesKeyPath) {
  std::string table = kTable;
  table.replace(table.find("8e7"), 3, "8e300");
  const InputError e = ErrorOf(table);
  EXPECT_EQ(e.key_path(), "blade.sections_file[1].EA");
  EXPECT_NE(std::string(e.what()).find("magnitude at most 1e+15"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace rotorbeam
