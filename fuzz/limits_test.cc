// The size limits of the case reader (case_reader.cc): each one refuses a case past it with
// an InputError that names the key path and the limit, and the largest inputs within the
// limits (the worst ones for yaml-cpp and for the model builder) are read, and built, within
// the memory budget of fuzz/README.md.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>

#include "read_and_build.h"
#include "rotorbeam/mbs/input_error.h"

// AddressSanitizer's shadow memory and quarantine inflate the peak: the budget is for the
// uninstrumented program. GCC says so by __SANITIZE_ADDRESS__, clang by __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define ROTORBEAM_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTORBEAM_UNDER_ASAN 1
#endif
#endif
#ifndef ROTORBEAM_UNDER_ASAN
#define ROTORBEAM_UNDER_ASAN 0
#endif

namespace rotorbeam {
namespace {

// A valid case; the tests below grow one of its parts.
constexpr std::string_view kHead = "rotor: {omega: 10.0}\n";
constexpr std::string_view kAxis = "  axis: [{x: 0, y: 0, z: 0}, {x: 2, y: 0, z: 0}]\n";
constexpr std::string_view kSections =
    "  sections:\n"
    "    - {s: 0, I00: 1.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}\n";
constexpr std::string_view kMesh = "  mesh: {elements: 4}\n";

std::string Blade(std::string_view axis, std::string_view sections, std::string_view mesh,
                  std::string_view extra = "") {
  return std::string(kHead) + "blade:\n" + std::string(axis) + std::string(sections) +
         std::string(mesh) + std::string(extra);
}

/// `count` copies of `item` separated by `separator`.
std::string Repeat(std::string_view item, int count, std::string_view separator = "") {
  std::string out;
  for (int i = 0; i < count; ++i) {
    if (i > 0) out += separator;
    out += item;
  }
  return out;
}

/// The InputError that reading and building `yaml` throws (a failure if it throws none).
InputError ErrorOf(const std::string& yaml) {
  try {
    ReadAndBuild(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for a case of " << yaml.size() << " bytes";
  return InputError("", "", "");
}

void ExpectRefused(const std::string& yaml, std::string_view key_path, std::string_view text) {
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), key_path) << e.what();
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos)
      << "'" << e.what() << "' does not contain '" << text << "'";
}

TEST(CaseLimits, ValidBaseCase) { ReadAndBuild(Blade(kAxis, kSections, kMesh)); }

TEST(CaseLimits, FileOfMoreThanOneMiBIsRefusedUnparsed) {
  const std::string big = Blade(kAxis, kSections, kMesh) + "#" + std::string(1 << 20, 'x');
  ExpectRefused(big, "", "more than the limit of 1 MiB");
}

TEST(CaseLimits, NodeCountIsRefusedWhereItRunsOut) {
  // Nodes: the document, rotor, its map, 3 for omega and the key gravity, then the list and
  // its items; the 250001st node is item 249993.
  const std::string many =
      "rotor: {omega: 10.0, gravity: [" + Repeat("0", 250'000, ",") + "]}\n";
  ExpectRefused(many, "rotor.gravity[249993]", "more than 250000 YAML nodes");
}

// "Billion laughs": ten aliases of ten aliases ... of ten scalars, a small document whose
// tree, expanded, has 10^7 nodes.
TEST(CaseLimits, AliasesCountAsCopiesOfTheirAnchor) {
  std::ostringstream laughs;
  laughs << "l0: &l0 [" << Repeat("lol", 10, ", ") << "]\n";
  for (int level = 1; level <= 7; ++level) {
    std::ostringstream below;
    below << "*l" << level - 1;
    laughs << "l" << level << ": &l" << level << " [" << Repeat(below.str(), 10, ", ") << "]\n";
  }
  const InputError e = ErrorOf(laughs.str() + std::string(kHead));
  EXPECT_EQ(e.key_path().substr(0, 3), "l5[") << e.what();
  EXPECT_NE(std::string(e.what()).find("more than 250000 YAML nodes, an alias counting as a "
                                       "copy of its anchor's node"),
            std::string::npos)
      << e.what();
  // Sharing a value is fine: one section's shear stiffness in 2000 stations.
  std::string shared = "  sections:\n    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1, "
                       "GA: &ga [1.0e6, 1.0e6]}\n";
  for (int i = 1; i < 2000; ++i) {
    shared += "    - {s: " + std::to_string(i / 1999.0 * 2) +
              ", I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1, GA: *ga}\n";
  }
  ReadAndBuild(Blade(kAxis, shared, kMesh));
}

TEST(CaseLimits, AliasInsideItsOwnAnchorIsACycle) {
  ExpectRefused("rotor: &r {omega: 10.0, blades: *r}\n", "rotor.blades", "cycle");
}

TEST(CaseLimits, NestingDeeperThan32IsRefused) {
  ExpectRefused("rotor: " + std::string(40, '[') + std::string(40, ']') + "\n",
                "rotor" + Repeat("[0]", 31),
                "YAML nesting deeper than 32 levels");
}

TEST(CaseLimits, ScalarsOfMoreThan4096CharactersAreRefused) {
  ExpectRefused("name: " + std::string(5000, 'n') + "\n" + Blade(kAxis, kSections, kMesh), "name",
                "at most 4096 characters, got 5000");
  ExpectRefused(Blade(kAxis, kSections, "  mesh: {elements: " + std::string(4096, '0') + "4}\n"),
                "blade.mesh.elements", "at most 4096 characters, got 4097");
  // Exactly at the limit: a name is read (and then found fine).
  ReadAndBuild("name: " + std::string(4096, 'n') + "\n" + Blade(kAxis, kSections, kMesh));
}

TEST(CaseLimits, ListsAndTheMeshHaveCaps) {
  const std::string point = "{x: 0, y: 0, z: 0}";
  ExpectRefused(Blade("  axis: [" + Repeat(point, 2002, ", ") + "]\n", kSections, kMesh),
                "blade.axis", "at most 2001 axis points, got 2002");
  // As many as the mesh nodes, at the nodes, add no element; 999 interior ones away from a
  // node are one too many.
  std::string at_nodes = "  axis: [";
  for (int i = 0; i <= 2000; ++i) {
    at_nodes += (i ? ", {x: " : "{x: ") + std::to_string(2.0 * i / 2000) + ", y: 0, z: 0}";
  }
  const Case fine =
      ReadCaseString(Blade(at_nodes + "]\n", kSections, "  mesh: {elements: 2000}\n"), "fine.yaml");
  EXPECT_EQ(BuildModel(fine).element_count(), 2000);
  std::string off_nodes = "  axis: [{x: 0, y: 0, z: 0}";
  for (int i = 1; i <= 999; ++i) {
    off_nodes += ", {x: " + std::to_string(1.0 * i / 1000) + ", y: 0, z: 0}";
  }
  ExpectRefused(Blade(off_nodes + ", {x: 2, y: 0, z: 0}]\n", kSections, "  mesh: {elements: 1}\n"),
                "blade.axis[999]", "at most 998 interior axis points away from a mesh node");
  const std::string station = "{s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}";
  ExpectRefused(Blade(kAxis, "  sections: [" + Repeat(station, 2001, ", ") + "]\n", kMesh),
                "blade.sections", "at most 2000 section stations, got 2001");
  ExpectRefused(Blade(kAxis, kSections, "  mesh: {elements: 2001}\n"), "blade.mesh.elements",
                "from 1 to 2000");
  ExpectRefused(Blade(kAxis, kSections, "  mesh: {nodes_s: [" + Repeat("0", 2002, ", ") + "]}\n"),
                "blade.mesh.nodes_s", "at most 2001 node arc lengths, got 2002");
  ExpectRefused(Blade(kAxis, kSections, kMesh,
                      "  point_masses: [" + Repeat("{s: 1, mass: 1}", 10001, ", ") + "]\n"),
                "blade.point_masses", "at most 10000 point masses, got 10001");
  ExpectRefused("root: [" + Repeat("{offset: [0, 0, 0]}", 1001, ", ") + "]\n" +
                    Blade(kAxis, kSections, kMesh),
                "root", "at most 1000 root steps, got 1001");
  const std::string hinge = "{hinge: flap, stiffness: 1.0e4}";
  EXPECT_NO_THROW(ReadCaseString("root: [" + Repeat(hinge, 32, ", ") + "]\n" +
                                     Blade(kAxis, kSections, kMesh),
                                 "hinges.yaml"));
  ExpectRefused("root: [" + Repeat(hinge, 33, ", ") + "]\n" + Blade(kAxis, kSections, kMesh),
                "root[32]", "at most 32 hinges per blade, this is hinge 33");
}

/// Peak resident memory of this process so far [MB].
double PeakMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
}

/// The largest inputs within the limits, each the worst case of one cost: yaml-cpp's scanner
/// on a nested flow collection, the loaded tree, the mesh. The memory bound is meaningless
/// under AddressSanitizer, whose shadow memory and quarantine take their own.
TEST(CaseLimits, LargestInputsStayUnderTheMemoryBudget) {
  constexpr double kBudgetMegabytes = 300;
  const std::size_t file_limit = std::size_t{1} << 20;
  // 1 MiB of `[`: refused at nesting depth 32, after yaml-cpp scanned all of it.
  const std::string brackets = "rotor: " + std::string(file_limit - 8, '[');
  EXPECT_NE(std::string(ErrorOf(brackets).what()).find("nesting deeper"), std::string::npos);
  // 249992 nodes, all in one flow list inside another (yaml-cpp's scanner buffers it whole).
  const std::string flat = "rotor: {omega: 10.0, gravity: [[" + Repeat("0", 249'991, ",") + "]]}\n";
  EXPECT_NE(std::string(ErrorOf(flat).what()).find("rotor.gravity"), std::string::npos);
  // The most elements: 2000, and one more at nearly each of the 998 interior axis vertices and
  // 999 section jumps, crowded into a few elements so that few of them move a node instead.
  std::ostringstream axis;
  axis << std::setprecision(17) << "  axis:\n";
  for (int i = 0; i < 999; ++i) {
    axis << "    - {x: " << 0.02 * i / 999 << ", y: 0, z: " << (i % 2) * 1e-6 << "}\n";
  }
  axis << "    - {x: 2, y: 0, z: 0}\n";
  const Case zigzag = ReadCaseString(Blade(axis.str(), kSections, kMesh), "zigzag.yaml");
  const double length = BuildModel(zigzag).axis_length;
  std::ostringstream sections;
  sections << std::setprecision(17) << "  sections:\n";
  for (int i = 0; i < 2000; ++i) {
    const int jump = (i + 1) / 2;  // stations 2k-1 and 2k make the jump k
    const double s = i == 0 ? 0.0 : i == 1999 ? length : 0.03 + 0.02 * jump / 1000;
    sections << "    - {s: " << s << ", I00: " << 1 + i % 2
             << ", EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}\n";
  }
  const Case largest = ReadCaseString(
      Blade(axis.str(), sections.str(), "  mesh: {elements: 2000}\n"), "largest.yaml");
  EXPECT_GT(BuildModel(largest).element_count(), 3900);
#if ROTORBEAM_UNDER_ASAN
  GTEST_SKIP() << "peak " << PeakMegabytes() << " MB under AddressSanitizer, not checked";
#endif
  EXPECT_LT(PeakMegabytes(), kBudgetMegabytes);
}

}  // namespace
}  // namespace rotorbeam
