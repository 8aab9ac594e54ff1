// Case reader: YAML text -> validated Case (docs/case-file.md).
//
// Every check a user can fail throws InputError(file, key path, what was expected, line,
// column). Key paths look like `blade.sections[3].GJ` (list indices 0-based); line and column
// are 1-based, taken from the YAML node the message is about (0 where the parser gives none).
// The reader is strict on purpose: unknown keys, duplicate keys, quoted numbers, YAML 1.1
// booleans (yes/on) and non-finite numbers are all errors, so a typo is never silently read as
// something else.

#include "rotorbeam/io/case_reader.h"

#include "rotorbeam/io/provenance.h"
#include "rotorbeam/io/section_csv.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/force_element.h"
#include "rotorbeam/mbs/radial_axis.h"
#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {
namespace {

// Size limits against resource exhaustion, far above any real case; with them, reading a case
// and building its model peaks at about 250 MB (fuzz/README.md has the measurements).
// yaml-cpp 0.7's scanner holds about 240 bytes per byte of a nested flow collection (`[[[...`)
// before its parser, and so the probe below, sees any of it: only the file size bounds that.
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 20;  // 1 MiB
// A loaded node takes about 470 bytes: this bounds the tree to about 120 MB. 2000 stations
// with every key take 90000 nodes.
constexpr std::size_t kMaxYamlNodes = 250'000;
constexpr std::size_t kMaxNestingDepth = 32;    // a case nests 8 deep at most
constexpr std::size_t kMaxScalarLength = 4096;  // every key and value, the name too
constexpr std::size_t kMaxRootSteps = 1000;
// Each hinge borders every element's rows of the linearization (32 entries per element and
// hinge, in four sparse matrices) and adds three directions of the chain's derivatives: 32
// hinges on 2000 elements are about 0.1 GB. A real chain has up to six.
constexpr int kMaxHinges = 32;
// Axis vertices away from a mesh node and section jumps add mesh nodes: at most 2000 + 998 +
// 999 elements, about 25 kB each. A vertex at a node adds none, so there may be as many axis
// points as mesh nodes (an imported blade's twist given at each of its nodes, say).
constexpr std::size_t kMaxAxisPoints = 2001;
constexpr std::size_t kMaxOffNodeVertices = 998;
constexpr std::size_t kMaxSections = 2000;
constexpr std::size_t kMaxPointMasses = 10000;
constexpr std::size_t kMaxLoads = 10000;
constexpr std::size_t kMaxDampingRatios = 1000;
constexpr std::size_t kMaxMeshNodes = 2001;
constexpr std::size_t kMaxProfilePoints = 10000;
constexpr std::size_t kMaxForceElements = 100;
constexpr std::size_t kMaxTablePoints = 10000;
constexpr int kMaxElements = 2000;
constexpr int kMaxBlades = 64;
// The largest magnitude of any number of a case in its SI unit (docs/case-file.md). No real
// blade comes near: the stiffest section quantity, EA of a solid steel bar of 1 m^2, is 2e11 N;
// quasi-rigid idealizations use 1e12 (cases/propeller_moment.yaml); lengths, masses, times and
// loads of a rotor are far smaller. Past 1e15 a stiffness outweighs one of 1 by more than
// 1/eps = 4.5e15, so that a solve cannot see the smaller at all: a unit slip or a placeholder,
// not data (and from 1e154 on, squares overflow).
constexpr double kMaxMagnitude = 1e15;

// Tolerances, all relative.
constexpr double kRealizabilityTol = 1e-12;  // Cauchy-Schwarz bounds of the mass moments
constexpr double kArcLengthTol = 1e-9;       // of the axis length: s at the axis ends, segments
constexpr double kSymmetryTol = 1e-9;        // of max |entry| of a rigid-body inertia
constexpr double kSemiDefiniteTol = 1e-12;   // of max |entry|, smallest inertia eigenvalue
constexpr double kTurnBackTol = 1e-12;       // cosine of the angle between axis segments
// Of the axis length: a last station (and a point mass) this near the tip is at the tip. The
// length of a swept or bent axis is irrational, and a tip station copied to 7 significant
// digits misses it by up to 5e-7 of it, which kArcLengthTol would refuse.
constexpr double kTipTol = 1e-6;

// The keys of each map of a case, by the map's key path as messages print it (list items as
// `[i]`). The reader's unknown-key checks and AcceptedCaseKeys() use these lists alone; where a
// map's type or kind is known (omega_profile, root steps, time functions, structural damping),
// its keys are checked further against a subset.
using Keys = std::vector<std::string_view>;
const Keys kCaseKeys = {"name", "rotor", "hub", "root", "blade", "force_elements", "model"};
const Keys kHubKeys = {"support"};
const Keys kSupportKeys = {"x", "y", "z", "roll", "pitch"};
const Keys kSupportAxisKeys = {"mass", "inertia", "stiffness", "damping"};
const Keys kRotorKeys = {"omega", "blades", "gravity", "omega_profile", "blade_changes"};
const Keys kBladeChangeKeys = {"blade", "set"};
const Keys kOmegaProfileKeys = {"type", "omega", "duration", "points"};
const Keys kRootStepKeys = {"offset",      "hinge",  "stiffness", "damping",
                            "neutral_deg", "rotate", "angle_deg", "rigid_body", "name"};
const Keys kRigidBodyKeys = {"mass", "cg", "inertia"};
const Keys kBladeKeys = {"axis", "sections", "sections_file", "point_masses", "loads", "mesh"};
const Keys kAxisPointKeys = {"x", "y", "z", "twist_deg"};
const Keys kSectionKeys = {"s",  "r", "r_R", "I00", "I10",     "I01",    "I20",      "I02",
                           "I11", "EA", "EI_flap", "EI_lag", "EI_cross", "GJ",
                           "tension_center", "shear_center", "EA_polar", "GA"};
const Keys kPointMassKeys = {"s", "r", "r_R", "mass", "offset"};
const Keys kLoadKeys = {"s", "force", "moment", "time"};
const Keys kTimeFunctionKeys = {"type", "start", "duration", "points"};
const Keys kMeshKeys = {"elements", "nodes_s"};
const Keys kForceElementKeys = {"name",        "type",          "from",       "to",
                                "stiffness",   "damping",       "force_table", "damping_table",
                                "free_length"};
const Keys kMarkerKeys = {"body", "point", "s", "r", "r_R", "offset"};
const Keys kModelKeys = {"shape_functions", "geometric_stiffness", "structural_damping"};
const Keys kStructuralDampingKeys = {"type", "beta", "ratios"};

struct KeyTable {
  std::string_view path;  // of the map
  const Keys* keys;
};
const std::array<KeyTable, 21> kKeyTables = {{{"", &kCaseKeys},
                                              {"rotor", &kRotorKeys},
                                              {"rotor.blade_changes[i]", &kBladeChangeKeys},
                                              {"hub", &kHubKeys},
                                              {"hub.support", &kSupportKeys},
                                              {"hub.support.<direction>", &kSupportAxisKeys},
                                              {"rotor.omega_profile", &kOmegaProfileKeys},
                                              {"root[i]", &kRootStepKeys},
                                              {"root[i].rigid_body", &kRigidBodyKeys},
                                              {"blade", &kBladeKeys},
                                              {"blade.axis[i]", &kAxisPointKeys},
                                              {"blade.sections[i]", &kSectionKeys},
                                              {"blade.point_masses[i]", &kPointMassKeys},
                                              {"blade.loads[i]", &kLoadKeys},
                                              {"blade.loads[i].time", &kTimeFunctionKeys},
                                              {"blade.mesh", &kMeshKeys},
                                              {"force_elements[i]", &kForceElementKeys},
                                              {"force_elements[i].from", &kMarkerKeys},
                                              {"force_elements[i].to", &kMarkerKeys},
                                              {"model", &kModelKeys},
                                              {"model.structural_damping", &kStructuralDampingKeys}}};

constexpr std::string_view kFloatTag = "tag:yaml.org,2002:float";
constexpr std::string_view kIntTag = "tag:yaml.org,2002:int";

/// What a number must satisfy besides being finite.
enum class Bound { any, non_negative, positive };

/// The axis as stations refer to it: by arc length s, radius r or fraction of the radius r_R.
struct AxisStations {
  double length = 0.0;  // [m] arc length
  RadialAxis radial;
};

/// Which of the station keys a row has; where a station's message points.
std::string_view StationKey(const YAML::Node& row) {
  for (std::string_view key : {"r", "r_R"}) {
    if (row[std::string(key)].IsDefined()) return key;
  }
  return "s";
}

/// Reads `in` into `text`, stopping one block past `limit` bytes, so that a huge file (or
/// an endless stream) is refused without being read whole; false when it is over the limit.
bool ReadAtMost(std::istream& in, std::size_t limit, std::string* text) {
  std::array<char, 65536> buffer;
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0) {
    text->append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (text->size() > limit) return false;
  }
  return true;
}

/// A scalar's text, shortened and with control characters escaped, for messages.
std::string Excerpt(const std::string& text) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kMax) out += "...";
  return out;
}

/// Outcome of reading a scalar as a YAML 1.2 (core schema) decimal number.
enum class NumberText { finite, non_finite, out_of_range, not_a_number };

/// Parses `[-+]? ( \.[0-9]+ | [0-9]+ (\.[0-9]*)? ) ([eE] [-+]? [0-9]+)?`; recognizes the
/// YAML spellings of infinity and NaN (`.inf`, `-.Inf`, `.nan`, ...) as non_finite.
NumberText ParseNumber(std::string_view text, double* value) {
  std::string_view body = text;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
  for (std::string_view special : {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"}) {
    if (body == special) return NumberText::non_finite;
  }
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < body.size() && body[i] >= '0' && body[i] <= '9') ++i;
    return i - start;
  };
  std::size_t mantissa_digits = digits();
  if (i < body.size() && body[i] == '.') {
    ++i;
    mantissa_digits += digits();
  }
  if (mantissa_digits == 0) return NumberText::not_a_number;
  if (i < body.size() && (body[i] == 'e' || body[i] == 'E')) {
    ++i;
    if (i < body.size() && (body[i] == '+' || body[i] == '-')) ++i;
    if (digits() == 0) return NumberText::not_a_number;
  }
  if (i != body.size()) return NumberText::not_a_number;
  // std::from_chars takes no leading '+'.
  std::string_view digits_text = text.front() == '+' ? text.substr(1) : text;
  const auto [end, ec] =
      std::from_chars(digits_text.data(), digits_text.data() + digits_text.size(), *value);
  if (ec == std::errc::result_out_of_range) return NumberText::out_of_range;
  if (ec != std::errc() || end != digits_text.data() + digits_text.size()) {
    return NumberText::not_a_number;
  }
  return std::isfinite(*value) ? NumberText::finite : NumberText::out_of_range;
}

/// A plain (unquoted, untagged) scalar, or one explicitly tagged !!float / !!int.
bool IsNumericScalar(const YAML::Node& node) {
  return node.IsScalar() && (node.Tag() == "?" || node.Tag() == kFloatTag || node.Tag() == kIntTag);
}

/// What a node is, for "got ..." in messages.
std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Sequence:
      return node.size() == 1 ? std::string("a list of 1 item")
                              : fmt::format("a list of {} items", node.size());
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string text = Excerpt(node.Scalar());
  if (node.Tag() == "!") return fmt::format("the quoted string \"{}\"", text);
  if (IsNumericScalar(node)) {
    double unused = 0.0;
    if (ParseNumber(node.Scalar(), &unused) != NumberText::not_a_number) return text;
  }
  if (node.Tag() != "?") return fmt::format("'{}' tagged {}", text, Excerpt(node.Tag()));
  return fmt::format("'{}'", text);
}

std::string JoinKeys(const std::vector<std::string_view>& keys) {
  std::string out;
  for (std::string_view key : keys) {
    if (!out.empty()) out += ", ";
    out += key;
  }
  return out;
}

bool Contains(const std::vector<std::string_view>& keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::string Index(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }

std::string Member(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

/// Thrown by DocumentProbe where a document exceeds a size limit: the position, the key path
/// (as the reader would name it) and what was exceeded.
struct LimitExceeded {
  YAML::Mark mark;
  std::string path;
  std::string what;
};

/// Parser events of one document, reduced to where its root node starts and whether it is
/// null; builds no nodes. Stops the parse (throws LimitExceeded) at the first node past
/// kMaxYamlNodes, kMaxNestingDepth or kMaxScalarLength. Each alias counts as a copy of the
/// node its anchor names, so that aliases of aliases ("billion laughs") cannot multiply the
/// work of whatever walks the loaded tree; an alias inside its own anchor's node (a cycle,
/// which yaml-cpp 0.7 accepts) is refused.
class DocumentProbe : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Begin(mark, true, 1);
    End(anchor, 1, "");
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto size = anchor_sizes_.find(anchor);
    if (size == anchor_sizes_.end()) {
      Exceed(mark, "an alias inside the node its anchor names makes a cycle (the node would "
                   "contain itself)");
    }
    Begin(mark, false, size->second);
    End(YAML::NullAnchor, size->second, "");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    if (value.size() > kMaxScalarLength) {
      Exceed(mark, fmt::format("expected a YAML scalar of at most {} characters, got {} (a "
                               "limit against resource exhaustion)",
                               kMaxScalarLength, value.size()));
    }
    Begin(mark, false, 1);
    End(anchor, 1, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(mark, false, anchor);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(mark, true, anchor);
  }
  void OnMapEnd() override { Close(); }

  bool is_null() const { return root_is_null_; }
  const YAML::Mark& mark() const { return root_mark_; }

 private:
  /// An open collection; `items` counts its finished children (a map's keys and values).
  struct Frame {
    bool is_map;
    YAML::anchor_t anchor;
    std::size_t nodes_before;
    std::size_t items = 0;
    std::string key;  // of a map at a value: the key's text
  };

  [[noreturn]] void Exceed(const YAML::Mark& mark, std::string what) const {
    throw LimitExceeded{mark, Path(), std::move(what)};
  }

  /// The key path of the node being started: a map at a key is named by its own path.
  std::string Path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (!frame.is_map) {
        path = Index(path, frame.items);
      } else if (frame.items % 2 == 1) {
        path = Member(path, Excerpt(frame.key));
      }
    }
    return path;
  }

  /// Counts a node that stands for `size` nodes.
  void Begin(const YAML::Mark& mark, bool is_null, std::size_t size) {
    if (nodes_ == 0) {
      root_is_null_ = is_null;
      root_mark_ = mark;
    }
    nodes_ += size;
    if (nodes_ > kMaxYamlNodes) {
      Exceed(mark, fmt::format("the case has more than {} YAML nodes, an alias counting as a "
                               "copy of its anchor's node (a limit against resource "
                               "exhaustion)",
                               kMaxYamlNodes));
    }
  }

  /// Finishes a node of `size` nodes: records it for aliases and moves its parent on.
  void End(YAML::anchor_t anchor, std::size_t size, const std::string& scalar) {
    if (anchor != YAML::NullAnchor) anchor_sizes_[anchor] = size;
    if (frames_.empty()) return;
    Frame& parent = frames_.back();
    if (parent.is_map && parent.items % 2 == 0) parent.key = scalar;
    ++parent.items;
  }

  void Open(const YAML::Mark& mark, bool is_map, YAML::anchor_t anchor) {
    if (frames_.size() == kMaxNestingDepth) {
      Exceed(mark, fmt::format("YAML nesting deeper than {} levels (a limit against resource "
                               "exhaustion)",
                               kMaxNestingDepth));
    }
    const std::size_t nodes_before = nodes_;
    Begin(mark, false, 1);
    frames_.push_back({is_map, anchor, nodes_before, 0, {}});
  }

  void Close() {
    const Frame frame = frames_.back();
    frames_.pop_back();
    End(frame.anchor, nodes_ - frame.nodes_before, "");
  }

  std::size_t nodes_ = 0;
  std::vector<Frame> frames_;
  std::unordered_map<YAML::anchor_t, std::size_t> anchor_sizes_;
  bool root_is_null_ = true;
  YAML::Mark root_mark_ = YAML::Mark::null_mark();
};

class Map;

/// Reads one case; holds the file name every message is about.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  Case ReadCase(const std::string& yaml) const;
  /// The case of a loaded document (ReadCase's work after the YAML parser's).
  Case ReadDocument(const YAML::Node& document) const;
  /// The section tables read so far, with their hashes (Case::inputs after the case file).
  const std::vector<CaseInput>& tables() const { return tables_; }

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& what) const {
    const int line = mark.line >= 0 ? mark.line + 1 : 0;
    const int column = mark.line >= 0 && mark.column >= 0 ? mark.column + 1 : 0;
    throw InputError(file_, path, what, line, column);
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& what) const {
    Fail(node.Mark(), path, what);
  }

 private:
  double ReadNumber(const YAML::Node& node, const std::string& path, Bound bound) const;
  int ReadInteger(const YAML::Node& node, const std::string& path, int min, int max) const;
  bool ReadBool(const YAML::Node& node, const std::string& path) const;
  std::string ReadText(const YAML::Node& node, const std::string& path) const;
  /// A value named in E's NameTable.
  template <typename E>
  E ReadEnum(const YAML::Node& node, const std::string& path) const;
  template <int N>
  Eigen::Matrix<double, N, 1> ReadVector(const YAML::Node& node, const std::string& path,
                                         Bound bound = Bound::any) const;
  void CheckList(const YAML::Node& node, const std::string& path, std::size_t min, std::size_t max,
                 std::string_view items) const;

  Rotor ReadRotor(const YAML::Node& node, const std::string& path) const;
  std::vector<SupportAxisSpec> ReadHub(const YAML::Node& node, const std::string& path) const;
  /// `rotor.blade_changes` of `document`, each blade's case made into `c`.
  void ReadBladeChanges(const YAML::Node& node, const std::string& path,
                        const YAML::Node& document, Case* c) const;
  /// Sets `value` at the key path `segments` (from `k` on) of `node`; `where` names the
  /// change in messages, `done` the part of the path walked.
  void SetAtPath(YAML::Node node, const std::vector<std::string>& segments, std::size_t k,
                 const YAML::Node& value, const YAML::Node& key, const std::string& where,
                 const std::string& done) const;
  OmegaProfile ReadOmegaProfile(const YAML::Node& node, const std::string& path) const;
  std::vector<RootStep> ReadRoot(const YAML::Node& node, const std::string& path) const;
  RootStep ReadRootStep(const YAML::Node& node, const std::string& path) const;
  RigidBodySpec ReadRigidBody(const YAML::Node& node, const std::string& path) const;
  BladeSpec ReadBlade(const YAML::Node& node, const std::string& path,
                      const std::vector<RootStep>& root) const;
  double ReadAxis(const YAML::Node& node, const std::string& path,
                  std::vector<AxisPoint>* axis) const;
  std::vector<SectionStation> ReadSections(const YAML::Node& node, const std::string& path,
                                           const AxisStations& axis) const;
  SectionStation ReadSection(const YAML::Node& node, const std::string& path,
                             const AxisStations& axis, bool last) const;
  std::vector<SectionStation> ReadSectionsFile(const YAML::Node& node, const std::string& path,
                                               const AxisStations& axis) const;
  std::vector<PointMass> ReadPointMasses(const YAML::Node& node, const std::string& path,
                                         const AxisStations& axis) const;
  std::vector<ExternalLoad> ReadLoads(const YAML::Node& node, const std::string& path,
                                      double length) const;
  TimeFunction ReadTimeFunction(const YAML::Node& node, const std::string& path) const;
  MeshSpec ReadMesh(const YAML::Node& node, const std::string& path, double length) const;
  StructuralDampingSpec ReadStructuralDamping(const YAML::Node& node,
                                              const std::string& path) const;
  ModelOptions ReadModel(const YAML::Node& node, const std::string& path) const;
  std::vector<ForceElementSpec> ReadForceElements(const YAML::Node& node, const std::string& path,
                                                  const std::vector<RootStep>& root,
                                                  const AxisStations& axis) const;
  ForceElementSpec ReadForceElement(const YAML::Node& node, const std::string& path,
                                    const std::vector<RootStep>& root, const RootChain& chain,
                                    const AxisStations& axis) const;
  MarkerSpec ReadMarker(const YAML::Node& node, const std::string& path,
                        const std::vector<RootStep>& root, const AxisStations& axis) const;
  std::vector<std::pair<double, double>> ReadForceTable(const YAML::Node& node,
                                                        const std::string& path,
                                                        std::string_view columns) const;
  double ReadArcLength(const YAML::Node& node, const std::string& path, double length) const;
  double ReadStation(const Map& m, const AxisStations& axis, double tip_tol,
                     bool check_s_range) const;

  std::string file_;
  mutable std::vector<CaseInput> tables_;  // what ReadSectionsFile read (the reader is const)
};

/// A YAML map whose keys were checked on construction: scalar, known (in `allowed`) and
/// unique. yaml-cpp keeps every entry of a map with a repeated key, so iterating finds them.
class Map {
 public:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };

  /// `what` names the expected map in the message when `node` is not one.
  Map(const Reader& reader, const YAML::Node& node, std::string path,
      const std::vector<std::string_view>& allowed, std::string_view what)
      : reader_(reader), node_(node), path_(std::move(path)) {
    if (!node.IsMap()) {
      reader.Fail(node, path_, fmt::format("expected {}, got {}", what, Describe(node)));
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies: `it->` returns a temporary proxy, so references into it would dangle.
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar()) {
        reader.Fail(key, path_, fmt::format("expected a key name, got {}", Describe(key)));
      }
      const std::string& name = key.Scalar();
      if (!Contains(allowed, name)) {
        reader.Fail(key, Member(path_, Excerpt(name)),
                    fmt::format("unknown key '{}' (expected one of: {})", Excerpt(name),
                                JoinKeys(allowed)));
      }
      for (const Entry& entry : entries_) {
        if (entry.key == name) {
          const YAML::Mark first = entry.key_node.Mark();
          reader.Fail(
              key, Member(path_, name),
              fmt::format("duplicate key '{}' (first given on line {})", name, first.line + 1));
        }
      }
      entries_.push_back({name, key, value});
    }
  }

  /// The value of `key`, or nullptr when absent.
  const YAML::Node* Find(std::string_view key) const {
    for (const Entry& entry : entries_) {
      if (entry.key == key) return &entry.value;
    }
    return nullptr;
  }

  const YAML::Node& Required(std::string_view key) const {
    const YAML::Node* value = Find(key);
    if (value == nullptr) {
      reader_.Fail(node_, Member(path_, key), fmt::format("missing required key '{}'", key));
    }
    return *value;
  }

  /// The one entry whose key is among `keys`, or nullptr when there is none; a second one
  /// fails with the message `twice(first key, second key)`.
  template <typename F>
  const Entry* OneOf(const std::vector<std::string_view>& keys, F&& twice) const {
    const Entry* found = nullptr;
    for (const Entry& entry : entries_) {
      if (!Contains(keys, entry.key)) continue;
      if (found != nullptr) {
        reader_.Fail(entry.key_node, Path(entry.key), twice(found->key, entry.key));
      }
      found = &entry;
    }
    return found;
  }

  std::string Path(std::string_view key) const { return Member(path_, key); }
  const std::vector<Entry>& entries() const { return entries_; }

  /// Fails on the first key not in `allowed`, the keys of the map's kind (a subset of those it
  /// was read with); `what` names that kind ("a hinge step").
  void OnlyKeys(const std::vector<std::string_view>& allowed, std::string_view what) const {
    for (const Entry& entry : entries_) {
      if (!Contains(allowed, entry.key)) {
        reader_.Fail(entry.key_node, Path(entry.key),
                     fmt::format("key '{}' does not belong to {} (expected one of: {})",
                                 entry.key, what, JoinKeys(allowed)));
      }
    }
  }
  const YAML::Node& node() const { return node_; }

 private:
  const Reader& reader_;
  YAML::Node node_;
  std::string path_;
  std::vector<Entry> entries_;
};

double Reader::ReadNumber(const YAML::Node& node, const std::string& path, Bound bound) const {
  const char* expected = bound == Bound::positive       ? "a positive number"
                         : bound == Bound::non_negative ? "a number >= 0"
                                                        : "a number";
  double value = 0.0;
  const NumberText parsed =
      IsNumericScalar(node) ? ParseNumber(node.Scalar(), &value) : NumberText::not_a_number;
  switch (parsed) {
    case NumberText::not_a_number:
      Fail(node, path, fmt::format("expected {}, got {}", expected, Describe(node)));
    case NumberText::non_finite:
      Fail(node, path, fmt::format("expected {} (finite), got {}", expected, Describe(node)));
    case NumberText::out_of_range:
      Fail(node, path,
           fmt::format("expected {}, got {} (outside the range of double precision)", expected,
                       Describe(node)));
    case NumberText::finite:
      break;
  }
  if (std::abs(value) > kMaxMagnitude) {
    Fail(node, path,
         fmt::format("expected {} of magnitude at most {:g} (SI units; larger is not physical "
                     "for a rotor blade), got {}",
                     expected, kMaxMagnitude, Describe(node)));
  }
  if ((bound == Bound::positive && !(value > 0.0)) ||
      (bound == Bound::non_negative && !(value >= 0.0))) {
    Fail(node, path, fmt::format("expected {}, got {}", expected, Describe(node)));
  }
  return value;
}

int Reader::ReadInteger(const YAML::Node& node, const std::string& path, int min, int max) const {
  const double value = ReadNumber(node, path, Bound::any);
  if (value != std::floor(value) || value < min || value > max) {
    Fail(node, path,
         fmt::format("expected a whole number from {} to {}, got {}", min, max, Describe(node)));
  }
  return static_cast<int>(value);
}

bool Reader::ReadBool(const YAML::Node& node, const std::string& path) const {
  if (node.IsScalar() && node.Tag() == "?") {
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  Fail(node, path, fmt::format("expected true or false, got {}", Describe(node)));
}

std::string Reader::ReadText(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) {
    Fail(node, path, fmt::format("expected text, got {}", Describe(node)));
  }
  return node.Scalar();  // at most kMaxScalarLength characters (DocumentProbe)
}

template <typename E>
E Reader::ReadEnum(const YAML::Node& node, const std::string& path) const {
  std::vector<std::string_view> names;
  for (const EnumName<E>& n : NameTable<E>::names) {
    if (node.IsScalar() && node.Scalar() == n.name) return n.value;
    names.push_back(n.name);
  }
  Fail(node, path, fmt::format("expected one of {}, got {}", JoinKeys(names), Describe(node)));
}

void Reader::CheckList(const YAML::Node& node, const std::string& path, std::size_t min,
                       std::size_t max, std::string_view items) const {
  if (!node.IsSequence()) {
    Fail(node, path, fmt::format("expected a list of {}, got {}", items, Describe(node)));
  }
  const std::size_t n = node.size();
  if (n < min) {
    Fail(node, path, fmt::format("expected at least {} {}, got {}", min, items, n));
  }
  if (n > max) {
    Fail(node, path, fmt::format("expected at most {} {}, got {}", max, items, n));
  }
}

template <int N>
Eigen::Matrix<double, N, 1> Reader::ReadVector(const YAML::Node& node, const std::string& path,
                                               Bound bound) const {
  if (!node.IsSequence() || node.size() != N) {
    Fail(node, path, fmt::format("expected a list of {} numbers, got {}", N, Describe(node)));
  }
  Eigen::Matrix<double, N, 1> v;
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    v(static_cast<Eigen::Index>(i)) = ReadNumber(node[i], Index(path, i), bound);
  }
  return v;
}

/// Reads an arc length s in [0, length]; values within kArcLengthTol * length of an end are
/// set to that end exactly, so that stations and nodes meant to be at the tip are.
double Reader::ReadArcLength(const YAML::Node& node, const std::string& path, double length) const {
  double s = ReadNumber(node, path, Bound::any);
  const double tol = kArcLengthTol * length;
  if (std::abs(s) <= tol) s = 0.0;
  if (std::abs(s - length) <= tol) s = length;
  if (s < 0.0 || s > length) {
    Fail(node, path,
         fmt::format("expected an arc length within the axis [0, {}], got {}", length,
                     Describe(node)));
  }
  return s;
}

/// The arc length of the station of `m` (a section row or a point mass), given by exactly one of
/// s [m], r [m] (docs/case-file.md, "Stations by radius") or r_R. Values within kArcLengthTol of the root
/// or `tip_tol` of the tip (both of the axis length) are put there exactly. A radius must lie on
/// the blade; an s only where `check_s_range` (the section list checks its own ends, in its
/// own words).
double Reader::ReadStation(const Map& m, const AxisStations& axis, double tip_tol,
                           bool check_s_range) const {
  const Map::Entry* given =
      m.OneOf({"s", "r", "r_R"}, [](const std::string& first, const std::string& second) {
        return fmt::format("expected exactly one of s, r, r_R (the station by arc length, "
                           "radius or fraction of the radius), got both '{}' and '{}'",
                           first, second);
      });
  if (given == nullptr) {
    Fail(m.node(), m.Path("s"),
         "missing the station: expected one of the keys s (arc length along the axis, m), r "
         "(radius from the hub centre, m) or r_R (fraction of the blade's radius R)");
  }
  const std::string path = m.Path(given->key);
  const double value = ReadNumber(given->value, path, Bound::any);
  const double length = axis.length;
  const RadialAxis& radial = axis.radial;
  double s = value;
  if (given->key != "s") {
    if (const std::size_t k = radial.FirstTurnBack(); k != 0) {
      Fail(given->value, path,
           fmt::format("a station by {} needs an axis whose radius grows from point to point, "
                       "but blade.axis[{}] is at r = {:.9g} m after r = {:.9g} m (the axis "
                       "doubles back in x or runs across it); give s instead",
                       given->key, k, radial.r[k], radial.r[k - 1]));
    }
    s = radial.ArcLength(given->key == "r" ? value : value * radial.radius());
  }
  if (std::abs(s) <= kArcLengthTol * length) s = 0.0;
  if (std::abs(s - length) <= tip_tol * length) s = length;
  if (s >= 0.0 && s <= length) return s;
  const double r0 = radial.r.front(), radius = radial.radius();
  if (given->key == "r") {
    Fail(given->value, path,
         fmt::format("expected a radius on the blade, from its root at r = {:.9g} m to its tip "
                     "at R = {:.9g} m, got {}",
                     r0, radius, Describe(given->value)));
  }
  if (given->key == "r_R") {
    Fail(given->value, path,
         fmt::format("expected a fraction of the radius R = {:.9g} m on the blade, from {:.9g} "
                     "(its root) to 1 (its tip), got {}",
                     radius, r0 / radius, Describe(given->value)));
  }
  if (check_s_range) {
    Fail(given->value, path,
         fmt::format("expected an arc length within the axis [0, {}], got {}", length,
                     Describe(given->value)));
  }
  return s;
}

Case Reader::ReadCase(const std::string& yaml) const {
  const YAML::Mark nowhere = YAML::Mark::null_mark();
  if (yaml.size() > kMaxFileBytes) {
    Fail(nowhere, "",
         fmt::format("the case is {} bytes, more than the limit of {} MiB", yaml.size(),
                     kMaxFileBytes >> 20));
  }
  // yaml-cpp 0.7's LoadAll loops forever, allocating, on a stray ',' at document level
  // (a yaml-cpp 0.7 bug, fixed upstream). So the documents are counted with at
  // most two parser calls, which also check the size limits, and only then is the first one
  // loaded.
  YAML::Node document;
  try {
    std::istringstream stream(yaml);
    YAML::Parser parser(stream);
    DocumentProbe first;
    DocumentProbe second;
    const bool has_first = parser.HandleNextDocument(first);
    if (has_first && parser.HandleNextDocument(second)) {
      if (first.is_null() && second.is_null() && first.mark().pos == second.mark().pos) {
        Fail(first.mark(), "", "YAML syntax error: unexpected text where a document should be");
      }
      Fail(second.mark(), "", "expected one YAML document, got more than one");
    }
    if (!has_first || first.is_null()) {
      Fail(nowhere, "", "the case is empty: expected a map with the keys rotor and blade");
    }
    document = YAML::Load(yaml);
  } catch (const LimitExceeded& e) {
    Fail(e.mark, e.path, e.what);
  } catch (const YAML::Exception& e) {
    Fail(e.mark, "", fmt::format("YAML syntax error: {}", e.msg));
  }
  return ReadDocument(document);
}

Case Reader::ReadDocument(const YAML::Node& document) const {
  const Map top(*this, document, "", kCaseKeys,
                "a case (a map with the keys name, rotor, root, blade, model)");
  Case c;
  c.source = file_;
  if (const YAML::Node* name = top.Find("name")) c.name = ReadText(*name, top.Path("name"));
  c.rotor = ReadRotor(top.Required("rotor"), top.Path("rotor"));
  if (const YAML::Node* hub = top.Find("hub")) c.support = ReadHub(*hub, top.Path("hub"));
  if (const YAML::Node* root = top.Find("root")) c.root = ReadRoot(*root, top.Path("root"));
  c.blade = ReadBlade(top.Required("blade"), top.Path("blade"), c.root);
  if (const YAML::Node* f = top.Find("force_elements")) {
    AxisStations axis;
    for (std::size_t i = 1; i < c.blade.axis.size(); ++i) {
      axis.length += (c.blade.axis[i].position - c.blade.axis[i - 1].position).norm();
    }
    axis.radial = MakeRadialAxis(c.root, c.blade.axis);
    c.force_elements = ReadForceElements(*f, top.Path("force_elements"), c.root, axis);
  }
  if (const YAML::Node* model = top.Find("model")) c.model = ReadModel(*model, top.Path("model"));
  const Map rotor(*this, top.Required("rotor"), top.Path("rotor"), kRotorKeys, "");
  if (const YAML::Node* changes = rotor.Find("blade_changes")) {
    ReadBladeChanges(*changes, rotor.Path("blade_changes"), document, &c);
  }
  return c;
}

// A key path as messages print it, split at its dots: "blade", "sections[*]", "GJ".
std::vector<std::string> SplitKeyPath(const std::string& path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    out.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

// The key path with each index ([3] or [*]) written [i], as AcceptedCaseKeys() lists it;
// empty when an index is not a number or *.
std::string KeyPattern(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '[') {
      out += path[i];
      continue;
    }
    const std::size_t close = path.find(']', i);
    if (close == std::string::npos || close == i + 1) return {};
    const std::string index = path.substr(i + 1, close - i - 1);
    if (index != "*" && index.find_first_not_of("0123456789") != std::string::npos) return {};
    out += "[i]";
    i = close;
  }
  return out;
}

void Reader::SetAtPath(YAML::Node node, const std::vector<std::string>& segments, std::size_t k,
                       const YAML::Node& value, const YAML::Node& key, const std::string& where,
                       const std::string& done) const {
  const std::string& segment = segments[k];
  const std::size_t bracket = segment.find('[');
  const std::string name = segment.substr(0, bracket);
  const std::string here = done.empty() ? name : done + "." + name;
  if (!node.IsMap()) Fail(key, where, fmt::format("{} is not a map in the case", done));
  const bool last = k + 1 == segments.size() && bracket == std::string::npos;
  if (last) {  // the value, given or not (a default)
    node[name] = value;
    return;
  }
  YAML::Node child;
  bool found = false;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == name) {
      child = it->second;
      found = true;
    }
  }
  if (!found) Fail(key, where, fmt::format("the case has no {} to change", here));
  // the indices of this segment, in turn
  std::vector<YAML::Node> level = {child};
  std::string walked = here;
  for (std::size_t i = bracket; i != std::string::npos && i < segment.size();) {
    const std::size_t close = segment.find(']', i);
    const std::string index = segment.substr(i + 1, close - i - 1);
    std::vector<YAML::Node> next;
    for (const YAML::Node& n : level) {
      if (!n.IsSequence()) Fail(key, where, fmt::format("{} is not a list in the case", walked));
      if (index == "*") {
        for (std::size_t j = 0; j < n.size(); ++j) next.push_back(n[j]);
        continue;
      }
      const std::size_t j = index.size() > 9 ? n.size() : std::stoul(index);
      if (j >= n.size()) {
        Fail(key, where, fmt::format("{} has {} entries in the case: there is no {}[{}]", walked,
                                     n.size(), walked, j));
      }
      next.push_back(n[j]);
    }
    walked += "[" + index + "]";
    level = std::move(next);
    i = close + 1;
  }
  for (YAML::Node& n : level) {
    if (k + 1 == segments.size()) {  // an indexed last segment: the list item itself
      n = value;
      continue;
    }
    SetAtPath(n, segments, k + 1, value, key, where, walked);
  }
}

void Reader::ReadBladeChanges(const YAML::Node& node, const std::string& path,
                              const YAML::Node& document, Case* c) const {
  CheckList(node, path, 1, kMaxBlades, "blade changes");
  std::vector<std::string> accepted = AcceptedCaseKeys();
  std::sort(accepted.begin(), accepted.end());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item_path = Index(path, i);
    const Map m(*this, node[i], item_path, kBladeChangeKeys,
                "a blade change (a map with the keys blade and set)");
    BladeChange change;
    change.blade = ReadInteger(m.Required("blade"), m.Path("blade"), 1, c->rotor.blades) - 1;
    for (std::size_t j = 0; j < c->blade_changes.size(); ++j) {
      if (c->blade_changes[j].blade == change.blade) {
        Fail(m.Required("blade"), m.Path("blade"),
             fmt::format("blade {} is changed twice (first in {})", change.blade + 1,
                         Index(path, j)));
      }
    }
    const YAML::Node& set = m.Required("set");
    const std::string set_path = m.Path("set");
    if (!set.IsMap() || set.size() == 0) {
      Fail(set, set_path,
           fmt::format("expected a map of key paths to values (\"root[2].damping\": 0.0), got {}",
                       Describe(set)));
    }
    // The blade's document: the case without its blade changes, the values set.
    YAML::Node blade = YAML::Clone(document);
    blade["rotor"].remove("blade_changes");
    for (auto it = set.begin(); it != set.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar()) Fail(key, set_path, fmt::format("expected a key path, got {}", Describe(key)));
      const std::string& key_path = key.Scalar();
      const std::string where = Member(set_path, Excerpt(key_path));
      for (const auto& [given, text] : change.set) {
        if (given == key_path) Fail(key, where, fmt::format("the key path '{}' is given twice", Excerpt(key_path)));
      }
      const std::string pattern = KeyPattern(key_path);
      const std::string first = key_path.substr(0, key_path.find_first_of(".["));
      if (first != "root" && first != "blade" && first != "force_elements") {
        Fail(key, where,
             fmt::format("a blade change sets values of the blade, its root chain and its force "
                         "elements (key paths under root, blade, force_elements); '{}' is common "
                         "to the rotor",
                         Excerpt(key_path)));
      }
      if (pattern.empty() || !std::binary_search(accepted.begin(), accepted.end(), pattern)) {
        Fail(key, where,
             fmt::format("no such key path: '{}' (expected the key path of a value as messages "
                         "print it, a list's items by [index] or [*]: root[2].damping, "
                         "blade.sections[*].GJ)",
                         Excerpt(key_path)));
      }
      SetAtPath(blade, SplitKeyPath(key_path), 0, value, key, where, "");
      YAML::Emitter text;
      text.SetMapFormat(YAML::Flow);
      text.SetSeqFormat(YAML::Flow);
      text << value;
      change.set.emplace_back(key_path, text.c_str());
    }
    // Blade b's case: read as a case, its messages prefixed with the change's.
    const std::size_t tables = tables_.size();
    try {
      c->changed_blades.push_back(ReadDocument(blade));
    } catch (const InputError& e) {
      throw InputError(e.file(), item_path,
                       fmt::format("blade {} so changed: {}: {}", change.blade + 1, e.key_path(),
                                   e.what_expected()),
                       e.line(), e.column());
    }
    // Its section table: listed once, whether the case's own or another the change names.
    const std::vector<CaseInput> read(tables_.begin() + static_cast<std::ptrdiff_t>(tables),
                                      tables_.end());
    tables_.resize(tables);
    for (const CaseInput& t : read) {
      const bool listed = std::any_of(tables_.begin(), tables_.end(), [&](const CaseInput& x) {
        return x.file == t.file && x.sha256 == t.sha256;
      });
      if (!listed) tables_.push_back(t);
    }
    c->blade_changes.push_back(std::move(change));
  }
}

Rotor Reader::ReadRotor(const YAML::Node& node, const std::string& path) const {
  const Map m(*this, node, path, kRotorKeys,
              "a map with the keys omega, blades, gravity, omega_profile");
  Rotor rotor;
  rotor.omega = ReadNumber(m.Required("omega"), m.Path("omega"), Bound::non_negative);
  if (const YAML::Node* n = m.Find("blades")) {
    rotor.blades = ReadInteger(*n, m.Path("blades"), 1, kMaxBlades);
  }
  if (const YAML::Node* n = m.Find("gravity")) rotor.gravity = ReadVector<3>(*n, m.Path("gravity"));
  if (const YAML::Node* n = m.Find("omega_profile")) {
    rotor.omega_profile = ReadOmegaProfile(*n, m.Path("omega_profile"));
  }
  return rotor;
}

std::vector<SupportAxisSpec> Reader::ReadHub(const YAML::Node& node,
                                            const std::string& path) const {
  const Map hub(*this, node, path, kHubKeys, "a map with the key support");
  const YAML::Node* support = hub.Find("support");
  if (support == nullptr) return {};
  const Map m(*this, *support, hub.Path("support"), kSupportKeys,
              "a map of support directions (x, y, z, roll, pitch)");
  std::vector<SupportAxisSpec> axes;
  for (const EnumName<SupportDirection>& d : NameTable<SupportDirection>::names) {
    const YAML::Node* n = m.Find(d.name);
    if (n == nullptr) continue;
    const bool translation = !IsRotation(d.value);
    const std::string_view inertia = translation ? "mass" : "inertia";
    const Map a(*this, *n, m.Path(d.name), kSupportAxisKeys,
                fmt::format("a support direction (a map with the keys {}, stiffness, damping)",
                            inertia));
    a.OnlyKeys({inertia, "stiffness", "damping"},
               fmt::format("a support {} ({})", translation ? "translation" : "rotation",
                           translation ? "mass [kg]" : "inertia [kg m^2]"));
    SupportAxisSpec axis;
    axis.direction = d.value;
    axis.inertia = ReadNumber(a.Required(inertia), a.Path(inertia), Bound::positive);
    if (const YAML::Node* k = a.Find("stiffness")) {
      axis.stiffness = ReadNumber(*k, a.Path("stiffness"), Bound::non_negative);
    }
    if (const YAML::Node* c = a.Find("damping")) {
      axis.damping = ReadNumber(*c, a.Path("damping"), Bound::non_negative);
    }
    axes.push_back(axis);
  }
  return axes;
}

OmegaProfile Reader::ReadOmegaProfile(const YAML::Node& node, const std::string& path) const {
  const Map m(*this, node, path, kOmegaProfileKeys,
              "a map with the keys type and omega, duration (smooth_ramp) or points (table)");
  OmegaProfile profile;
  profile.type = ReadEnum<OmegaProfile::Type>(m.Required("type"), m.Path("type"));
  const bool ramp = profile.type == OmegaProfile::Type::smooth_ramp;
  const std::vector<std::string_view> allowed =
      ramp ? std::vector<std::string_view>{"type", "omega", "duration"}
           : std::vector<std::string_view>{"type", "points"};
  m.OnlyKeys(allowed, fmt::format("an omega_profile of type {}", NameOf(profile.type)));
  if (ramp) {
    profile.omega = ReadNumber(m.Required("omega"), m.Path("omega"), Bound::non_negative);
    profile.duration = ReadNumber(m.Required("duration"), m.Path("duration"), Bound::positive);
    return profile;
  }
  const YAML::Node& points = m.Required("points");
  const std::string points_path = m.Path("points");
  CheckList(points, points_path, 2, kMaxProfilePoints, "points [t, omega]");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const YAML::Node point = points[i];
    const std::string point_path = Index(points_path, i);
    if (!point.IsSequence() || point.size() != 2) {
      Fail(point, point_path,
           fmt::format("expected a point [t, omega] (a list of 2 numbers), got {}",
                       Describe(point)));
    }
    const double t = ReadNumber(point[0], Index(point_path, 0), Bound::non_negative);
    const double omega = ReadNumber(point[1], Index(point_path, 1), Bound::non_negative);
    if (!profile.table.empty() && !(t > profile.table.back().first)) {
      Fail(point[0], Index(point_path, 0),
           fmt::format("expected times t increasing strictly, got {} after {}", t,
                       profile.table.back().first));
    }
    profile.table.emplace_back(t, omega);
  }
  return profile;
}

std::vector<RootStep> Reader::ReadRoot(const YAML::Node& node, const std::string& path) const {
  CheckList(node, path, 0, kMaxRootSteps, "root steps");
  std::vector<RootStep> steps;
  steps.reserve(node.size());
  int hinges = 0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    steps.push_back(ReadRootStep(node[i], Index(path, i)));
    const std::string& name = steps.back().name;
    for (std::size_t k = 0; k < i && !name.empty(); ++k) {
      if (steps[k].name == name) {
        Fail(node[i]["name"], Member(Index(path, i), "name"),
             fmt::format("the name '{}' is already that of root[{}]: names must be unique", name,
                         k));
      }
    }
    if (steps.back().kind == RootStep::Kind::hinge && ++hinges > kMaxHinges) {
      Fail(node[i], Index(path, i),
           fmt::format("at most {} hinges per blade, this is hinge {}", kMaxHinges, hinges));
    }
  }
  return steps;
}

RootStep Reader::ReadRootStep(const YAML::Node& node, const std::string& path) const {
  static const std::vector<std::string_view> kKinds = {"offset", "hinge", "rotate", "rigid_body"};
  const Map m(*this, node, path, kRootStepKeys,
              "a root step (a map with one of the keys offset, hinge, rotate, rigid_body)");
  const Map::Entry* kind =
      m.OneOf(kKinds, [](const std::string& first, const std::string& second) {
        return fmt::format("a root step is exactly one of offset, hinge, rotate, rigid_body; "
                           "this one is already '{}' (make '{}' a list item of its own)",
                           first, second);
      });
  if (kind == nullptr) {
    Fail(node, path, "expected a root step with one of the keys offset, hinge, rotate, rigid_body");
  }
  std::vector<std::string_view> allowed = {kind->key, "name"};
  if (kind->key == "hinge") allowed = {"hinge", "stiffness", "damping", "neutral_deg", "name"};
  if (kind->key == "rotate") allowed = {"rotate", "angle_deg", "name"};
  m.OnlyKeys(allowed, fmt::format("a {} step", kind->key));

  RootStep step;
  if (const YAML::Node* n = m.Find("name")) {
    step.name = ReadText(*n, m.Path("name"));
    if (step.name.empty() || step.name == "hub" || step.name == "support" ||
        step.name == "blade") {
      Fail(*n, m.Path("name"),
           fmt::format("expected a name for the frame after this step other than hub, support "
                       "and blade (which markers use for those bodies), got '{}'",
                       step.name));
    }
  }
  const std::string kind_path = m.Path(kind->key);
  if (kind->key == "offset") {
    step.kind = RootStep::Kind::offset;
    step.offset = ReadVector<3>(kind->value, kind_path);
  } else if (kind->key == "hinge") {
    step.kind = RootStep::Kind::hinge;
    step.hinge = ReadEnum<HingeAxis>(kind->value, kind_path);
    if (const YAML::Node* n = m.Find("stiffness")) {
      step.stiffness = ReadNumber(*n, m.Path("stiffness"), Bound::non_negative);
    }
    if (const YAML::Node* n = m.Find("damping")) {
      step.damping = ReadNumber(*n, m.Path("damping"), Bound::non_negative);
    }
    if (const YAML::Node* n = m.Find("neutral_deg")) {
      step.neutral_deg = ReadNumber(*n, m.Path("neutral_deg"), Bound::any);
    }
  } else if (kind->key == "rotate") {
    step.kind = RootStep::Kind::rotate;
    step.rotate = ReadEnum<RotateAxis>(kind->value, kind_path);
    step.angle_deg = ReadNumber(m.Required("angle_deg"), m.Path("angle_deg"), Bound::any);
  } else {
    step.kind = RootStep::Kind::rigid_body;
    step.rigid_body = ReadRigidBody(kind->value, kind_path);
  }
  return step;
}

std::vector<ForceElementSpec> Reader::ReadForceElements(const YAML::Node& node,
                                                        const std::string& path,
                                                        const std::vector<RootStep>& root,
                                                        const AxisStations& axis) const {
  CheckList(node, path, 0, kMaxForceElements, "force elements");
  std::vector<ForceElementSpec> elements;
  const RootChain chain = MakeRootChain(root);
  for (std::size_t i = 0; i < node.size(); ++i) {
    elements.push_back(ReadForceElement(node[i], Index(path, i), root, chain, axis));
    for (std::size_t k = 0; k < i; ++k) {
      if (elements[k].name == elements.back().name) {
        Fail(node[i]["name"], Member(Index(path, i), "name"),
             fmt::format("the name '{}' is already that of {}[{}]: names must be unique",
                         elements.back().name, path, k));
      }
    }
  }
  return elements;
}

ForceElementSpec Reader::ReadForceElement(const YAML::Node& node, const std::string& path,
                                          const std::vector<RootStep>& root,
                                          const RootChain& chain,
                                          const AxisStations& axis) const {
  const Map m(*this, node, path, kForceElementKeys,
              "a force element (a map with the keys name, type, from, to and its properties)");
  ForceElementSpec f;
  f.key_path = path;
  f.name = path;
  if (const YAML::Node* n = m.Find("name")) f.name = ReadText(*n, m.Path("name"));
  f.type = ReadEnum<ForceElementSpec::Type>(m.Required("type"), m.Path("type"));
  const bool spring = f.type == ForceElementSpec::Type::spring_damper;
  const std::vector<std::string_view> allowed =
      spring ? std::vector<std::string_view>{"name", "type", "from", "to", "stiffness", "damping",
                                             "force_table", "damping_table", "free_length"}
             : std::vector<std::string_view>{"name", "type", "from", "to", "stiffness", "damping"};
  m.OnlyKeys(allowed, fmt::format("a force element of type {}", NameOf(f.type)));
  f.from = ReadMarker(m.Required("from"), m.Path("from"), root, axis);
  f.to = ReadMarker(m.Required("to"), m.Path("to"), root, axis);
  if (!MarkersMoveApart(chain, f.from, f.to)) {
    Fail(m.Required("to"), m.Path("to"),
         "expected markers on two bodies that a hinge moves relative to each other: no hinge "
         "lies between from and to, so the element would do nothing");
  }
  if (!spring) {
    f.stiffness = ReadVector<6>(m.Required("stiffness"), m.Path("stiffness"), Bound::non_negative);
    if (const YAML::Node* n = m.Find("damping")) {
      f.damping6 = ReadVector<6>(*n, m.Path("damping"), Bound::non_negative);
    }
    return f;
  }
  const auto read_law = [&](std::string_view coefficient, std::string_view table,
                            std::string_view columns, ForceLawSpec* law) {
    const YAML::Node* c = m.Find(coefficient);
    const YAML::Node* t = m.Find(table);
    if (c != nullptr && t != nullptr) {
      Fail(*t, m.Path(table), fmt::format("expected {} or {}, not both", coefficient, table));
    }
    if (c != nullptr) law->coefficient = ReadNumber(*c, m.Path(coefficient), Bound::non_negative);
    if (t != nullptr) law->table = ReadForceTable(*t, m.Path(table), columns);
    return c != nullptr || t != nullptr;
  };
  const bool elastic = read_law("stiffness", "force_table", "[elongation_m, force_N]", &f.elastic);
  const bool damped = read_law("damping", "damping_table", "[rate_m_s, force_N]", &f.damping);
  if (!elastic && !damped) {
    Fail(node, path,
         "expected a spring_damper with stiffness or force_table, damping or damping_table "
         "(or both)");
  }
  if (const YAML::Node* n = m.Find("free_length")) {
    f.free_length_reference = n->IsScalar() && n->Scalar() == "reference";
    if (!f.free_length_reference) {
      f.free_length = ReadNumber(*n, m.Path("free_length"), Bound::positive);
    }
  }
  return f;
}

MarkerSpec Reader::ReadMarker(const YAML::Node& node, const std::string& path,
                              const std::vector<RootStep>& root, const AxisStations& axis) const {
  const Map m(*this, node, path, kMarkerKeys,
              "a marker (a map with the keys body and point, or body: blade with s (or r or "
              "r_R) and offset)");
  const YAML::Node& body = m.Required("body");
  const std::string name = ReadText(body, m.Path("body"));
  MarkerSpec marker;
  std::vector<std::string_view> names = {"hub", "blade"};
  for (std::size_t i = 0; i < root.size(); ++i) {
    if (root[i].name.empty()) continue;
    names.push_back(root[i].name);
    if (root[i].name == name) {
      marker.body = MarkerSpec::Body::chain;
      marker.root_step = static_cast<int>(i);
    }
  }
  if (name == "blade") marker.body = MarkerSpec::Body::blade;
  if (name == "support") {
    Fail(body, m.Path("body"),
         fmt::format("markers on the support are not supported in this version: expected one "
                     "of {}",
                     JoinKeys(names)));
  }
  if (name != "hub" && name != "blade" && marker.root_step < 0) {
    Fail(body, m.Path("body"),
         fmt::format("expected hub, blade or the name of a root step (the frame after it; here "
                     "{}), got '{}'",
                     JoinKeys(names), Excerpt(name)));
  }
  const bool blade = marker.body == MarkerSpec::Body::blade;
  const std::vector<std::string_view> allowed =
      blade ? std::vector<std::string_view>{"body", "s", "r", "r_R", "offset"}
            : std::vector<std::string_view>{"body", "point"};
  m.OnlyKeys(allowed, blade ? "a marker on the blade" : "a marker on a rigid body");
  if (!blade) {
    marker.point = ReadVector<3>(m.Required("point"), m.Path("point"));
    return marker;
  }
  marker.s = ReadStation(m, axis, kTipTol, true);
  if (const YAML::Node* n = m.Find("offset")) marker.offset = ReadVector<2>(*n, m.Path("offset"));
  return marker;
}

std::vector<std::pair<double, double>> Reader::ReadForceTable(const YAML::Node& node,
                                                              const std::string& path,
                                                              std::string_view columns) const {
  CheckList(node, path, 2, kMaxTablePoints, fmt::format("points {}", columns));
  std::vector<std::pair<double, double>> table;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node point = node[i];
    const std::string point_path = Index(path, i);
    if (!point.IsSequence() || point.size() != 2) {
      Fail(point, point_path,
           fmt::format("expected a point {} (a list of 2 numbers), got {}", columns,
                       Describe(point)));
    }
    const double x = ReadNumber(point[0], Index(point_path, 0), Bound::any);
    const double force = ReadNumber(point[1], Index(point_path, 1), Bound::any);
    if (!table.empty() && !(x > table.back().first)) {
      Fail(point[0], Index(point_path, 0),
           fmt::format("expected the first column increasing strictly, got {} after {}", x,
                       table.back().first));
    }
    table.emplace_back(x, force);
  }
  return table;
}

RigidBodySpec Reader::ReadRigidBody(const YAML::Node& node, const std::string& path) const {
  const Map m(*this, node, path, kRigidBodyKeys,
              "a rigid body (a map with the keys mass, cg, inertia)");
  RigidBodySpec body;
  body.mass = ReadNumber(m.Required("mass"), m.Path("mass"), Bound::positive);
  if (const YAML::Node* n = m.Find("cg")) body.cg = ReadVector<3>(*n, m.Path("cg"));
  const YAML::Node* inertia = m.Find("inertia");
  if (inertia == nullptr) return body;

  const std::string inertia_path = m.Path("inertia");
  const char* kShape = "expected a 3x3 inertia matrix (a list of 3 rows of 3 numbers)";
  if (!inertia->IsSequence() || inertia->size() != 3) {
    Fail(*inertia, inertia_path, fmt::format("{}, got {}", kShape, Describe(*inertia)));
  }
  Eigen::Matrix3d J;
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node row = (*inertia)[i];
    if (!row.IsSequence() || row.size() != 3) {
      Fail(row, Index(inertia_path, i), fmt::format("{}, got {}", kShape, Describe(row)));
    }
    for (std::size_t j = 0; j < 3; ++j) {
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          ReadNumber(row[j], Index(Index(inertia_path, i), j), Bound::any);
    }
  }
  const double scale = J.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(J(i, j) - J(j, i)) > kSymmetryTol * scale) {
        const auto row = static_cast<std::size_t>(j);
        const auto col = static_cast<std::size_t>(i);
        Fail((*inertia)[row][col], Index(Index(inertia_path, row), col),
             fmt::format("expected a symmetric inertia matrix, but [{}][{}] = {} and [{}][{}] = {}",
                         i, j, J(i, j), j, i, J(j, i)));
      }
    }
  }
  body.inertia = 0.5 * (J + J.transpose());
  if (scale > 0.0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(body.inertia / scale,
                                                             Eigen::EigenvaluesOnly);
    const Eigen::Vector3d lambda = eig.eigenvalues() * scale;
    if (eig.info() != Eigen::Success || lambda.minCoeff() < -kSemiDefiniteTol * scale) {
      Fail(*inertia, inertia_path,
           fmt::format("expected a positive semi-definite inertia matrix, its eigenvalues are "
                       "{}, {}, {} kg m^2",
                       lambda(0), lambda(1), lambda(2)));
    }
  }
  return body;
}

// The interior axis vertex that is the first past kMaxOffNodeVertices away from a mesh node
// (within PlaceNodes' 1e-9 of the length, model.cc), or 0.
int VertexPastOffNodeLimit(const BladeSpec& blade, double length) {
  std::vector<double> nodes = blade.mesh.nodes_s;
  if (nodes.empty()) {
    for (int i = 0; i <= blade.mesh.elements; ++i) {
      nodes.push_back(length * i / blade.mesh.elements);
    }
  }
  const double eps = 1e-9 * length;
  std::size_t off = 0;
  double s = 0.0;
  for (std::size_t i = 1; i + 1 < blade.axis.size(); ++i) {
    s += (blade.axis[i].position - blade.axis[i - 1].position).norm();
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), s - eps);
    if ((it == nodes.end() || *it > s + eps) && ++off > kMaxOffNodeVertices) {
      return static_cast<int>(i);
    }
  }
  return 0;
}

BladeSpec Reader::ReadBlade(const YAML::Node& node, const std::string& path,
                            const std::vector<RootStep>& root) const {
  const Map m(*this, node, path, kBladeKeys,
              "a map with the keys axis, sections (or sections_file), point_masses, loads, mesh");
  BladeSpec blade;
  AxisStations axis;
  axis.length = ReadAxis(m.Required("axis"), m.Path("axis"), &blade.axis);
  axis.radial = MakeRadialAxis(root, blade.axis);
  const double length = axis.length;
  const YAML::Node* file = m.Find("sections_file");
  if (file != nullptr && m.Find("sections") != nullptr) {
    Fail(*file, m.Path("sections_file"), "expected sections or sections_file, not both");
  }
  blade.sections = file != nullptr
                       ? ReadSectionsFile(*file, m.Path("sections_file"), axis)
                       : ReadSections(m.Required("sections"), m.Path("sections"), axis);
  if (const YAML::Node* n = m.Find("point_masses")) {
    blade.point_masses = ReadPointMasses(*n, m.Path("point_masses"), axis);
  }
  if (const YAML::Node* n = m.Find("loads")) blade.loads = ReadLoads(*n, m.Path("loads"), length);
  blade.mesh = ReadMesh(m.Required("mesh"), m.Path("mesh"), length);
  const int off = VertexPastOffNodeLimit(blade, length);
  if (off > 0) {
    Fail(m.Required("axis")[off], Index(m.Path("axis"), off),
         fmt::format("expected at most {} interior axis points away from a mesh node (each "
                     "adds one), got more",
                     kMaxOffNodeVertices));
  }
  return blade;
}

/// Reads the polyline axis and returns its arc length [m].
double Reader::ReadAxis(const YAML::Node& node, const std::string& path,
                        std::vector<AxisPoint>* axis) const {
  CheckList(node, path, 2, kMaxAxisPoints, "axis points");
  axis->reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const Map m(*this, node[i], Index(path, i), kAxisPointKeys,
                "an axis point (a map with the keys x, y, z, twist_deg)");
    AxisPoint point;
    point.position = {ReadNumber(m.Required("x"), m.Path("x"), Bound::any),
                      ReadNumber(m.Required("y"), m.Path("y"), Bound::any),
                      ReadNumber(m.Required("z"), m.Path("z"), Bound::any)};
    if (const YAML::Node* n = m.Find("twist_deg")) {
      point.twist_deg = ReadNumber(*n, m.Path("twist_deg"), Bound::any);
    }
    axis->push_back(point);
  }

  // norm() as in the model builder, so that both get the same length, and an axis whose
  // squared lengths overflow there (an arc length of inf, then NaN) is refused here.
  std::vector<Eigen::Vector3d> segments;
  double length = 0.0;
  for (std::size_t i = 1; i < axis->size(); ++i) {
    segments.push_back((*axis)[i].position - (*axis)[i - 1].position);
    length += segments.back().norm();
  }
  if (!std::isfinite(length)) {
    Fail(node, path, "expected an axis of finite length, its length overflows");
  }
  if (!(length > 0.0)) {
    Fail(node, path, "expected an axis of non-zero length, all its points coincide");
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double segment_length = segments[k].norm();
    if (segment_length <= kArcLengthTol * length) {
      Fail(node[k + 1], Index(path, k + 1),
           fmt::format("expected a point apart from the previous one, got a segment of length "
                       "{} m (zero-length segment; axis length {} m)",
                       segment_length, length));
    }
    if (k > 0) {
      const Eigen::Vector3d a = segments[k - 1] / segments[k - 1].stableNorm();
      const Eigen::Vector3d b = segments[k] / segment_length;
      if (a.dot(b) < -kTurnBackTol) {
        const double angle_deg = std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
        Fail(node[k], Index(path, k),
             fmt::format("expected the axis to turn by at most 90 degrees at a point, it turns "
                         "by {:.6g} degrees here",
                         angle_deg));
      }
    }
  }
  return length;
}

/// `blade.sections_file`: a CSV table (section_csv.h), relative to the case file's folder.
std::vector<SectionStation> Reader::ReadSectionsFile(const YAML::Node& node,
                                                     const std::string& path,
                                                     const AxisStations& axis) const {
  const std::string name = ReadText(node, path);
  const std::filesystem::path csv =
      std::filesystem::path(file_).parent_path() / std::filesystem::path(name);
  // A regular file only: a pipe or a device could block or never end.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(csv, ec)) {
    Fail(node, path, fmt::format("cannot open the section table '{}' (not a regular file)",
                                 csv.string()));
  }
  std::ifstream in(csv, std::ios::binary);
  if (!in) Fail(node, path, fmt::format("cannot open the section table '{}'", csv.string()));
  std::string text;
  if (!ReadAtMost(in, kMaxFileBytes, &text)) {
    Fail(node, path, fmt::format("the section table is larger than the limit of {} MiB",
                                 kMaxFileBytes >> 20));
  }
  tables_.push_back({name, Sha256Hex(text)});
  const Reader table(csv.string());
  const std::string yaml = SectionCsvToYaml(text, csv.string(), path);
  YAML::Node rows;
  try {
    rows = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    table.Fail(e.mark, path, fmt::format("cannot read the table: {}", e.msg));
  }
  if (!rows.IsSequence()) table.Fail(YAML::Mark::null_mark(), path, "expected rows of stations");
  return table.ReadSections(rows, path, axis);
}

SectionStation Reader::ReadSection(const YAML::Node& node, const std::string& path,
                                  const AxisStations& axis, bool last) const {
  const Map m(*this, node, path, kSectionKeys,
              "a section station (a map with the keys s (or r or r_R), I00, EA, EI_flap, EI_lag, "
              "GJ, ...)");
  const auto optional = [&](std::string_view key, Bound bound) {
    const YAML::Node* n = m.Find(key);
    return n == nullptr ? 0.0 : ReadNumber(*n, m.Path(key), bound);
  };
  SectionStation st;
  // Only the last station snaps to the tip with kTipTol: one before it so near is a jump.
  st.s = ReadStation(m, axis, last ? kTipTol : kArcLengthTol, false);
  st.I00 = ReadNumber(m.Required("I00"), m.Path("I00"), Bound::positive);
  st.I10 = optional("I10", Bound::any);
  st.I01 = optional("I01", Bound::any);
  st.I20 = optional("I20", Bound::non_negative);
  st.I02 = optional("I02", Bound::non_negative);
  st.I11 = optional("I11", Bound::any);
  st.EA = ReadNumber(m.Required("EA"), m.Path("EA"), Bound::positive);
  st.EI_flap = ReadNumber(m.Required("EI_flap"), m.Path("EI_flap"), Bound::positive);
  st.EI_lag = ReadNumber(m.Required("EI_lag"), m.Path("EI_lag"), Bound::positive);
  st.EI_cross = optional("EI_cross", Bound::any);
  st.GJ = ReadNumber(m.Required("GJ"), m.Path("GJ"), Bound::positive);
  if (const YAML::Node* n = m.Find("tension_center")) {
    st.tension_center = ReadVector<2>(*n, m.Path("tension_center"));
  }
  if (const YAML::Node* n = m.Find("shear_center")) {
    st.shear_center = ReadVector<2>(*n, m.Path("shear_center"));
  }
  st.EA_polar = optional("EA_polar", Bound::non_negative);
  if (const YAML::Node* n = m.Find("GA")) {
    st.GA = ReadVector<2>(*n, m.Path("GA"), Bound::non_negative);
  }

  // Realizable mass moments of a density rho >= 0 over the section (Cauchy-Schwarz):
  // I10^2 <= I00 I20, I01^2 <= I00 I02, I11^2 <= I20 I02. Written with square roots so that
  // large values cannot overflow.
  const double slack = std::sqrt(1.0 + kRealizabilityTol);
  const auto check_moment = [&](std::string_view key, double value, double bound,
                                std::string_view rule) {
    const YAML::Node* n = m.Find(key);  // absent: value 0, which always passes
    if (n != nullptr && std::abs(value) > bound * slack) {
      Fail(*n, m.Path(key),
           fmt::format("the mass distribution is not realizable: expected {} (I00 = {}, I10 = "
                       "{}, I01 = {}, I20 = {}, I02 = {}, I11 = {})",
                       rule, st.I00, st.I10, st.I01, st.I20, st.I02, st.I11));
    }
  };
  check_moment("I10", st.I10, std::sqrt(st.I00) * std::sqrt(st.I20), "I10^2 <= I00*I20");
  check_moment("I01", st.I01, std::sqrt(st.I00) * std::sqrt(st.I02), "I01^2 <= I00*I02");
  check_moment("I11", st.I11, std::sqrt(st.I20) * std::sqrt(st.I02), "I11^2 <= I20*I02");
  // Positive definite bending stiffness [[EI_lag, EI_cross], [EI_cross, EI_flap]].
  const YAML::Node* ei_cross = m.Find("EI_cross");
  if (ei_cross != nullptr &&
      !(std::abs(st.EI_cross) < std::sqrt(st.EI_flap) * std::sqrt(st.EI_lag))) {
    Fail(*ei_cross, m.Path("EI_cross"),
         fmt::format("expected a positive definite bending stiffness (EI_cross^2 < "
                     "EI_flap*EI_lag), got EI_cross = {}, EI_flap = {}, EI_lag = {}",
                     st.EI_cross, st.EI_flap, st.EI_lag));
  }
  return st;
}

std::vector<SectionStation> Reader::ReadSections(const YAML::Node& node, const std::string& path,
                                                 const AxisStations& axis) const {
  CheckList(node, path, 1, kMaxSections, "section stations");
  std::vector<SectionStation> sections;
  sections.reserve(node.size());
  const double length = axis.length;
  // A station's message points at the key it was given by (s, r or r_R).
  const auto s_node = [&](std::size_t i) { return node[i][std::string(StationKey(node[i]))]; };
  const auto s_path = [&](std::size_t i) { return Member(Index(path, i), StationKey(node[i])); };
  for (std::size_t i = 0; i < node.size(); ++i) {
    const SectionStation st = ReadSection(node[i], Index(path, i), axis, i + 1 == node.size());
    if (i > 0 && st.s < sections[i - 1].s) {
      Fail(s_node(i), s_path(i),
           fmt::format("expected stations sorted by s (non-decreasing), got s = {} after s = {}",
                       st.s, sections[i - 1].s));
    }
    if (i > 1 && st.s == sections[i - 2].s) {
      Fail(s_node(i), s_path(i),
           fmt::format("expected at most two stations at the same s (a jump), this is the "
                       "third at s = {}",
                       st.s));
    }
    sections.push_back(st);
  }

  if (sections.size() == 1) {
    // One station: a uniform blade; its s only has to lie on the axis.
    if (sections[0].s < 0.0 || sections[0].s > length) {
      Fail(s_node(0), s_path(0),
           fmt::format("expected s within the axis [0, {}], got {}", length, sections[0].s));
    }
  } else {
    if (sections.front().s != 0.0) {
      Fail(s_node(0), s_path(0),
           fmt::format("expected the first station at s = 0 (stations cover the whole axis), "
                       "got {}",
                       sections.front().s));
    }
    const std::size_t last = sections.size() - 1;
    if (sections[last].s != length) {
      Fail(s_node(last), s_path(last),
           fmt::format("expected the last station at the axis length s = {} (stations cover "
                       "the whole axis), got {}",
                       length, sections[last].s));
    }
    if (sections[1].s == 0.0) {
      Fail(s_node(1), s_path(1),
           "expected one station at s = 0, got two (a jump at an end of the axis has no effect)");
    }
    if (sections[last - 1].s == length) {
      Fail(s_node(last), s_path(last),
           fmt::format("expected one station at the tip s = {}, got two (a jump at an end of the "
                       "axis has no effect)",
                       length));
    }
  }

  // GA = 0 means shear-rigid, so it cannot be interpolated with a positive GA.
  for (int k = 0; k < 2; ++k) {
    const bool rigid = sections[0].GA(k) == 0.0;
    for (std::size_t i = 1; i < sections.size(); ++i) {
      if ((sections[i].GA(k) == 0.0) != rigid) {
        const YAML::Node ga = node[i]["GA"];
        Fail(ga.IsDefined() ? ga : node[i], Index(path, i) + ".GA",
             fmt::format("expected GA[{}] zero at every station (shear-rigid) or positive at "
                         "every station, got {} here and {} at station 0",
                         k, sections[i].GA(k), sections[0].GA(k)));
      }
    }
  }
  return sections;
}

std::vector<PointMass> Reader::ReadPointMasses(const YAML::Node& node, const std::string& path,
                                               const AxisStations& axis) const {
  CheckList(node, path, 0, kMaxPointMasses, "point masses");
  std::vector<PointMass> masses;
  masses.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const Map m(*this, node[i], Index(path, i), kPointMassKeys,
                "a point mass (a map with the keys s (or r or r_R), mass, offset)");
    PointMass pm;
    pm.s = ReadStation(m, axis, kTipTol, true);
    pm.mass = ReadNumber(m.Required("mass"), m.Path("mass"), Bound::positive);
    if (const YAML::Node* n = m.Find("offset")) pm.offset = ReadVector<3>(*n, m.Path("offset"));
    masses.push_back(pm);
  }
  return masses;
}

MeshSpec Reader::ReadMesh(const YAML::Node& node, const std::string& path, double length) const {
  const Map m(*this, node, path, kMeshKeys,
              "a mesh (a map with the key elements or nodes_s)");
  const YAML::Node* elements = m.Find("elements");
  const YAML::Node* nodes = m.Find("nodes_s");
  if (elements != nullptr && nodes != nullptr) {
    Fail(node, path, "expected one of elements or nodes_s, got both");
  }
  if (elements == nullptr && nodes == nullptr) {
    Fail(node, path, "expected one of elements or nodes_s, got neither");
  }
  MeshSpec mesh;
  if (elements != nullptr) {
    mesh.elements = ReadInteger(*elements, m.Path("elements"), 1, kMaxElements);
    return mesh;
  }
  const std::string nodes_path = m.Path("nodes_s");
  CheckList(*nodes, nodes_path, 2, kMaxMeshNodes, "node arc lengths");
  for (std::size_t i = 0; i < nodes->size(); ++i) {
    const YAML::Node n = (*nodes)[i];
    const double s = ReadArcLength(n, Index(nodes_path, i), length);
    if (i == 0 && s != 0.0) {
      Fail(n, Index(nodes_path, i),
           fmt::format("expected the first node at s = 0, got {}", Describe(n)));
    }
    if (i > 0 && !(s > mesh.nodes_s.back())) {
      Fail(n, Index(nodes_path, i),
           fmt::format("expected node arc lengths increasing strictly, got {} after {}", s,
                       mesh.nodes_s.back()));
    }
    mesh.nodes_s.push_back(s);
  }
  if (mesh.nodes_s.back() != length) {
    const std::size_t last = nodes->size() - 1;
    Fail((*nodes)[last], Index(nodes_path, last),
         fmt::format("expected the last node at the axis length s = {}, got {}", length,
                     mesh.nodes_s.back()));
  }
  return mesh;
}

std::vector<ExternalLoad> Reader::ReadLoads(const YAML::Node& node, const std::string& path,
                                            double length) const {
  CheckList(node, path, 0, kMaxLoads, "loads");
  std::vector<ExternalLoad> loads;
  loads.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const Map m(*this, node[i], Index(path, i), kLoadKeys,
                "a load (a map with the keys s, force, moment, time)");
    ExternalLoad load;
    load.s = ReadArcLength(m.Required("s"), m.Path("s"), length);
    if (const YAML::Node* n = m.Find("force")) load.force = ReadVector<3>(*n, m.Path("force"));
    if (const YAML::Node* n = m.Find("moment")) load.moment = ReadVector<3>(*n, m.Path("moment"));
    if (const YAML::Node* n = m.Find("time")) load.time = ReadTimeFunction(*n, m.Path("time"));
    loads.push_back(load);
  }
  return loads;
}

TimeFunction Reader::ReadTimeFunction(const YAML::Node& node, const std::string& path) const {
  const Map m(*this, node, path, kTimeFunctionKeys,
              "a time function (a map with the key type and start, duration or points)");
  TimeFunction f;
  f.type = ReadEnum<TimeFunction::Type>(m.Required("type"), m.Path("type"));
  std::vector<std::string_view> allowed = {"type"};
  if (f.type == TimeFunction::Type::step) allowed = {"type", "start"};
  if (f.type == TimeFunction::Type::pulse) allowed = {"type", "start", "duration"};
  if (f.type == TimeFunction::Type::table) allowed = {"type", "points"};
  m.OnlyKeys(allowed, "a time function of this type");
  if (f.type == TimeFunction::Type::step || f.type == TimeFunction::Type::pulse) {
    f.start = ReadNumber(m.Required("start"), m.Path("start"), Bound::non_negative);
  }
  if (f.type == TimeFunction::Type::pulse) {
    f.duration = ReadNumber(m.Required("duration"), m.Path("duration"), Bound::positive);
  }
  if (f.type != TimeFunction::Type::table) return f;
  const YAML::Node& points = m.Required("points");
  const std::string points_path = m.Path("points");
  CheckList(points, points_path, 1, kMaxProfilePoints, "points [t, factor]");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const YAML::Node point = points[i];
    const std::string point_path = Index(points_path, i);
    if (!point.IsSequence() || point.size() != 2) {
      Fail(point, point_path,
           fmt::format("expected a point [t, factor] (a list of 2 numbers), got {}",
                       Describe(point)));
    }
    const double t = ReadNumber(point[0], Index(point_path, 0), Bound::non_negative);
    const double factor = ReadNumber(point[1], Index(point_path, 1), Bound::any);
    if (!f.table.empty() && !(t > f.table.back().first)) {
      Fail(point[0], Index(point_path, 0),
           fmt::format("expected times t increasing strictly, got {} after {}", t,
                       f.table.back().first));
    }
    f.table.emplace_back(t, factor);
  }
  return f;
}

StructuralDampingSpec Reader::ReadStructuralDamping(const YAML::Node& node,
                                                    const std::string& path) const {
  const Map m(*this, node, path, kStructuralDampingKeys,
              "a map with the keys type and beta (stiffness_proportional) or ratios (modal)");
  StructuralDampingSpec d;
  d.type = ReadEnum<StructuralDampingSpec::Type>(m.Required("type"), m.Path("type"));
  std::vector<std::string_view> allowed = {"type"};
  if (d.type == StructuralDampingSpec::Type::stiffness_proportional) allowed = {"type", "beta"};
  if (d.type == StructuralDampingSpec::Type::modal) allowed = {"type", "ratios"};
  m.OnlyKeys(allowed, "structural damping of this type");
  if (d.type == StructuralDampingSpec::Type::stiffness_proportional) {
    d.beta = ReadNumber(m.Required("beta"), m.Path("beta"), Bound::non_negative);
  }
  if (d.type == StructuralDampingSpec::Type::modal) {
    const YAML::Node& ratios = m.Required("ratios");
    CheckList(ratios, m.Path("ratios"), 1, kMaxDampingRatios, "damping ratios");
    for (std::size_t i = 0; i < ratios.size(); ++i) {
      const double zeta = ReadNumber(ratios[i], Index(m.Path("ratios"), i), Bound::non_negative);
      if (zeta >= 1.0) {
        Fail(ratios[i], Index(m.Path("ratios"), i),
             fmt::format("expected a damping ratio below 1 (underdamped), got {}", zeta));
      }
      d.ratios.push_back(zeta);
    }
  }
  return d;
}

ModelOptions Reader::ReadModel(const YAML::Node& node, const std::string& path) const {
  const Map m(*this, node, path, kModelKeys,
              "a map with the keys shape_functions, geometric_stiffness, structural_damping");
  ModelOptions model;
  if (const YAML::Node* n = m.Find("shape_functions")) {
    model.shape_functions = ReadEnum<ShapeFunctions>(*n, m.Path("shape_functions"));
  }
  if (const YAML::Node* n = m.Find("geometric_stiffness")) {
    model.geometric_stiffness = ReadBool(*n, m.Path("geometric_stiffness"));
  }
  if (const YAML::Node* n = m.Find("structural_damping")) {
    model.structural_damping = ReadStructuralDamping(*n, m.Path("structural_damping"));
  }
  return model;
}

}  // namespace

Case ReadCaseFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, "", "cannot read the case file: it is a directory");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw InputError(path, "",
                     fmt::format("cannot open the case file: {}",
                                 error != 0 ? std::strerror(error) : "unknown error"));
  }
  std::string text;
  if (!ReadAtMost(in, kMaxFileBytes, &text)) {
    throw InputError(path, "", fmt::format("the case file is larger than the limit of {} MiB",
                                           kMaxFileBytes >> 20));
  }
  if (in.bad()) throw InputError(path, "", "cannot read the case file: read error");
  return ReadCaseString(text, path);
}

std::vector<std::string> AcceptedCaseKeys() {
  std::vector<std::string> paths;
  for (const KeyTable& table : kKeyTables) {
    for (std::string_view key : *table.keys) {
      paths.push_back(table.path.empty() ? std::string(key)
                                         : fmt::format("{}.{}", table.path, key));
    }
  }
  return paths;
}

Case ReadCaseString(const std::string& yaml, const std::string& source) {
  const Reader reader(source);
  Case c = reader.ReadCase(yaml);
  c.inputs.push_back({source, Sha256Hex(yaml)});
  c.inputs.insert(c.inputs.end(), reader.tables().begin(), reader.tables().end());
  return c;
}

}  // namespace rotorbeam
