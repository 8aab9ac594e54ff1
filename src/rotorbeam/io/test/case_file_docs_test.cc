// docs/case-file.md documents every key the case reader accepts: each key path of
// AcceptedCaseKeys() (the list the reader's unknown-key check uses) and each column of a
// section table (SectionCsvColumns()) appears there in backticks, e.g. `blade.sections[i].GJ`.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/io/section_csv.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

std::string ReadCaseFileDocs() {
  const std::string path = testing::SourcePath("docs/case-file.md");
  std::ifstream in(path);
  if (!in) {
    ADD_FAILURE() << "cannot read " << path;
    return {};
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AcceptedCaseKeys, ListsTheReadersKeysOnce) {
  const std::vector<std::string> keys = AcceptedCaseKeys();
  const std::set<std::string> unique(keys.begin(), keys.end());
  EXPECT_EQ(unique.size(), keys.size());
  for (const char* key : {"name", "rotor.omega", "rotor.omega_profile.points", "root[i].hinge",
                          "root[i].rigid_body.inertia", "blade.axis[i].twist_deg",
                          "blade.sections[i].GJ", "blade.sections_file",
                          "blade.loads[i].time.type", "blade.mesh.nodes_s",
                          "model.structural_damping.ratios"}) {
    EXPECT_EQ(unique.count(key), 1u) << key;
  }
}

TEST(AcceptedCaseKeys, EveryKeyIsInDocsCaseFileMd) {
  const std::string docs = ReadCaseFileDocs();
  ASSERT_FALSE(docs.empty());
  for (const std::string& key : AcceptedCaseKeys()) {
    EXPECT_NE(docs.find("`" + key + "`"), std::string::npos)
        << "docs/case-file.md does not name the case key `" << key << "`";
  }
  for (const std::string& column : SectionCsvColumns()) {
    EXPECT_NE(docs.find("`" + column + "`"), std::string::npos)
        << "docs/case-file.md does not name the section-table column `" << column << "`";
  }
}

}  // namespace
}  // namespace rotorbeam
