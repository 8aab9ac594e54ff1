// Replays the fuzz corpora through what the fuzz target runs (read_and_build.h), in every
// build: the findings in fuzz/regression/ (each one crashed, leaked, hung or ran out of memory
// before its fix), the seeds in fuzz/seed/, the example cases and the bad-input files. Each
// must end as a case or an InputError, nothing else.

#include <gtest/gtest.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "read_and_build.h"
#include "rotorbeam/mbs/input_error.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Replays every file of `folder` (relative to the source tree); returns how many.
int Replay(const std::string& folder) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourcePath(folder))) {
    if (!entry.is_regular_file()) continue;
    const std::string name = folder + "/" + entry.path().filename().string();
    ++count;
    try {
      ReadAndBuild(ReadBytes(entry.path()));
    } catch (const InputError&) {
      // Bad input, refused as it should be.
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": an exception other than InputError escaped: " << e.what();
    } catch (...) {
      ADD_FAILURE() << name << ": an exception of an unknown type escaped";
    }
  }
  return count;
}

class CorpusReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusReplay, EveryFileIsACaseOrAnInputError) {
  EXPECT_GT(Replay(GetParam()), 0) << GetParam() << " is empty";
}

INSTANTIATE_TEST_SUITE_P(Corpora, CorpusReplay,
                         ::testing::Values("fuzz/regression", "fuzz/seed", "cases",
                                           "validation/bad_input"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '/') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace rotorbeam
