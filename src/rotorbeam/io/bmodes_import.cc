// BModes v3 blade -> rotorbeam case (docs/bmodes.md has the mapping, field by field).
//
// Reading. BModes itself reads its files by position (one value per line, comment lines
// skipped by count; BModes.f90, ReadVar/ReadCom). Here a value line is recognised by its
// label, the field name that BModes' templates put after the value ("60.0  rot_rpm: ..."),
// so that blank lines, tabs, extra comment lines and CRLF endings do no harm and a missing or
// misspelled field is named instead of shifting every later value by one line. Text after
// the label is a comment. The element boundaries el_loc may span several lines.
//
// Signs. BModes' wind-turbine inputs (User's Guide, "Section properties file" and "Blade-tip
// mass properties") use the blade frame of FAST: x normal to the chord toward the flap
// (downwind) side, y along the chord toward the trailing edge, z along the blade; twist and
// pitch positive toward feather. BModes turns them into its internal rotorcraft form by
// negating the twist, the pitch, the chordwise offsets and cm_loc (BModes.f90, id_form = 1).
// rotorbeam's section frame is (zeta, xi, eta) = (z, -y, x): xi toward the leading edge, eta
// toward the flap side, twist positive leading edge up, which is the same rotorcraft form.

#include "rotorbeam/io/bmodes_import.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <string_view>
#include <utility>

#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {
namespace {

constexpr std::size_t kMaxBmiFileBytes = std::size_t{16} << 20;  // each file: 16 MiB
// nselt + 1 axis points and at least nselt elements: within the case reader's 2001 axis
// points and 2000 elements (docs/case-file.md).
constexpr int kMaxBmiElements = 2000;
// Each BModes element is split into equal rotorbeam elements, at least this many over the
// blade (docs/bmodes.md, "Mesh"): rotorbeam's cubic Hermite elements then put the six
// lowest modes of BModes' Test01 within 0.1% of a mesh twice as fine.
constexpr int kMinElements = 96;
constexpr int kMaxBmiSections = 100000;
constexpr double kEndTol = 1e-9;  // sec_loc / el_loc within this of 0 or 1 are taken as 0, 1
constexpr double kInertiaTol = 1e-12;  // relative, realizability of the tip-mass inertia
constexpr double kDegToRad = std::numbers::pi / 180.0;

// The thirteen columns of the section-property file (User's Guide, "Section properties file").
constexpr std::array<std::string_view, 13> kColumns = {
    "sec_loc",   "str_tw",    "tw_iner",  "mass_den", "flp_iner", "edge_iner", "flp_stff",
    "edge_stff", "tor_stff", "axial_stff", "cg_offst", "sc_offst", "tc_offst"};

// A field of the main file: its name, the other label BModes' templates use for it, and
// whether rotorbeam needs it (the output controls are read by BModes only).
struct FieldSpec {
  std::string_view name;
  std::string_view alias;
  bool required;
};

constexpr FieldSpec kMainFields[] = {
    {"Echo", "", false},
    {"beam_type", "", true},
    {"rot_rpm", "romg", true},
    {"rpm_mult", "romg_mult", true},
    {"radius", "", true},
    {"hub_rad", "rroot", true},
    {"precone", "btp", true},
    {"bl_thp", "", true},
    {"hub_conn", "", true},
    {"modepr", "", false},
    {"TabDelim", "", false},
    {"mid_node_tw", "", false},
    {"tip_mass", "", true},
    {"cm_loc", "", true},
    {"cm_axial", "", true},
    {"ixx_tip", "", true},
    {"iyy_tip", "", true},
    {"izz_tip", "", true},
    {"ixy_tip", "", true},
    {"izx_tip", "", true},
    {"iyz_tip", "", true},
    {"id_mat", "", true},
    {"sec_props_file", "", true},
    {"sec_mass_mult", "", true},
    {"flp_iner_mult", "", true},
    {"lag_iner_mult", "", true},
    {"flp_stff_mult", "", true},
    {"edge_stff_mult", "", true},
    {"tor_stff_mult", "", true},
    {"axial_stff_mult", "", true},
    {"cg_offst_mult", "", true},
    {"sc_offst_mult", "", true},
    {"tc_offst_mult", "", true},
    {"nselt", "", true},
};

// Labels of BModes' tower inputs (User's Guide, "Tower support subsystem"): no blade has them.
constexpr std::string_view kTowerLabels[] = {
    "tow_support", "n_attachments", "n_wires", "node_attach", "wire_stfness", "th_wire",
    "draft", "cm_pform", "mass_pform", "ref_msl", "n_secs_m_distr", "n_secs_k_distr"};

struct Line {
  int number = 0;
  std::vector<std::string> tokens;
};

// Splits on blanks and tabs (and commas, which Fortran list-directed input also accepts);
// a token that starts with a quote runs to the matching quote.
std::vector<std::string> Tokenize(std::string_view text) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; };
  while (i < text.size()) {
    if (blank(text[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    if (text[i] == '\'' || text[i] == '"') {
      const std::size_t close = text.find(text[i], i + 1);
      j = close == std::string_view::npos ? text.size() : close + 1;
    } else {
      while (j < text.size() && !blank(text[j])) ++j;
    }
    tokens.emplace_back(text.substr(i, j - i));
    i = j;
  }
  return tokens;
}

std::vector<Line> SplitLines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  int number = 1;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back({number++, Tokenize(std::string_view(text).substr(start, end - start))});
    start = end + 1;
  }
  return lines;
}

// A Fortran real: 1, 1., 1.5E+06, 1.5d6. Whole token, finite.
std::optional<double> ParseNumber(std::string token) {
  std::replace(token.begin(), token.end(), 'd', 'e');
  std::replace(token.begin(), token.end(), 'D', 'e');
  const char* first = token.data();
  if (!token.empty() && token[0] == '+') ++first;
  double value = 0;
  const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// A Fortran logical as BModes' templates write it: t, f, true, false, .true., .false.
std::optional<bool> ParseLogical(std::string token) {
  std::transform(token.begin(), token.end(), token.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (token == "t" || token == "true" || token == ".true.") return true;
  if (token == "f" || token == "false" || token == ".false.") return false;
  return std::nullopt;
}

bool IsQuoted(std::string_view token) {
  return token.size() >= 2 && (token[0] == '\'' || token[0] == '"') &&
         token.back() == token[0];
}

bool LooksLikeValue(const std::string& token) {
  return ParseNumber(token).has_value() || IsQuoted(token) || ParseLogical(token).has_value();
}

bool IsIdentifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// The label of a value line: its second token without a trailing colon.
std::string LabelOf(const Line& line) {
  if (line.tokens.size() < 2) return "";
  std::string label = line.tokens[1];
  if (!label.empty() && label.back() == ':') label.pop_back();
  return label;
}

std::string ReadWholeFile(const std::string& path, const std::string& what,
                          const std::string& cited_by, const std::string& field, int line) {
  std::error_code ec;
  const auto fail = [&](const std::string& why) {
    if (cited_by.empty()) throw InputError(path, "", fmt::format("cannot read the {}: {}", what, why));
    throw InputError(cited_by, field, fmt::format("cannot read the {} '{}': {}", what, path, why),
                     line);
  };
  if (std::filesystem::is_directory(path, ec)) fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("no such file or not readable");
  std::string text;
  std::array<char, 65536> buffer;
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0) {
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBmiFileBytes) fail("larger than the limit of 16 MiB");
  }
  if (in.bad()) fail("read error");
  return text;
}

// A value read from a line, kept with its position for messages.
struct Value {
  std::string token;
  int line = 0;
};

class MainFileParser {
 public:
  explicit MainFileParser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what, int line) const {
    throw InputError(file_, field, what, line);
  }

  BModesBlade Parse(const std::string& text) {
    const std::vector<Line> lines = SplitLines(text);
    BModesBlade b;
    b.bmi_file = file_;
    if (lines.size() >= 2) b.title = TitleOf(text);
    int el_loc_count = 0;  // once nselt is read: the el_loc values expected, until read
    int el_loc_line = 0;
    for (std::size_t k = 2; k < lines.size(); ++k) {  // line 1: header, line 2: title
      const Line& line = lines[k];
      if (line.tokens.empty()) continue;
      if (el_loc_count > 0) {
        if (ReadElLoc(line, el_loc_count, &b.el_loc)) el_loc_count = 0;
        continue;
      }
      const std::string label = LabelOf(line);
      if (std::find(std::begin(kTowerLabels), std::end(kTowerLabels), label) !=
          std::end(kTowerLabels)) {
        Fail(label, "a tower support input (guy wires, platform): towers cannot be imported, "
                    "rotorbeam models rotor blades",
             line.number);
      }
      const FieldSpec* spec = Find(label);
      if (spec == nullptr) {
        if (LooksLikeValue(line.tokens[0]) && IsIdentifier(label)) {
          Fail(label, fmt::format("unknown field '{}' (a misspelled BModes field name?)", label),
               line.number);
        }
        continue;  // a comment or section-header line
      }
      const std::string name(spec->name);
      if (values_.count(name) != 0) {
        Fail(name, fmt::format("given twice (first on line {})", values_[name].line),
             line.number);
      }
      values_[name] = {line.tokens[0], line.number};
      b.lines.emplace_back(name, line.number);
      if (name == "nselt") {
        const int nselt = Integer("nselt", 1, kMaxBmiElements);
        el_loc_count = nselt + 1;
        el_loc_line = line.number;
      }
    }
    if (el_loc_count > 0) {
      Fail("el_loc",
           fmt::format("expected nselt + 1 = {} element boundaries after nselt (line {}), got "
                       "{} before the end of the file",
                       el_loc_count, el_loc_line, b.el_loc.size()),
           static_cast<int>(lines.size()));
    }
    for (const FieldSpec& spec : kMainFields) {
      if (spec.required && values_.count(std::string(spec.name)) == 0) {
        Fail(std::string(spec.name),
             fmt::format("missing: expected a line '<value> {}' in the main input file",
                         spec.name),
             0);
      }
    }
    if (!el_loc_line) Fail("el_loc", "missing", 0);
    b.lines.emplace_back("el_loc", el_loc_first_line_);
    Fill(&b);
    return b;
  }

  const std::map<std::string, Value>& values() const { return values_; }

 private:
  static std::string TitleOf(const std::string& text) {
    std::size_t start = text.find('\n');
    if (start == std::string::npos) return "";
    ++start;
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string title = text.substr(start, end - start);
    title.erase(std::remove_if(title.begin(), title.end(),
                               [](char c) { return static_cast<unsigned char>(c) < 0x20; }),
                title.end());
    const auto first = title.find_first_not_of(' ');
    if (first == std::string::npos) return "";
    return title.substr(first, title.find_last_not_of(' ') - first + 1);
  }

  static const FieldSpec* Find(const std::string& label) {
    for (const FieldSpec& spec : kMainFields) {
      if (label == spec.name || (!spec.alias.empty() && label == spec.alias)) return &spec;
    }
    return nullptr;
  }

  // Consumes el_loc values from one line; true when all `count` are read. Lines before the
  // first value (the "Distance of element boundary nodes ..." comment) are skipped.
  bool ReadElLoc(const Line& line, int count, std::vector<double>* el_loc) {
    if (!ParseNumber(line.tokens[0])) {
      if (el_loc->empty()) return false;
      Fail("el_loc",
           fmt::format("expected nselt + 1 = {} element boundaries, got {} before '{}'", count,
                       el_loc->size(), line.tokens[0]),
           line.number);
    }
    if (el_loc->empty()) el_loc_first_line_ = line.number;
    for (const std::string& token : line.tokens) {
      const std::optional<double> v = ParseNumber(token);
      if (!v) break;  // the rest of the line is a comment
      if (static_cast<int>(el_loc->size()) == count) {
        Fail("el_loc",
             fmt::format("expected nselt + 1 = {} element boundaries, got more (extra value {})",
                         count, token),
             line.number);
      }
      el_loc->push_back(*v);
    }
    return static_cast<int>(el_loc->size()) == count;
  }

  double Number(const std::string& field) const {
    const Value& v = values_.at(field);
    const std::optional<double> x = ParseNumber(v.token);
    if (!x) Fail(field, fmt::format("expected a finite number, got '{}'", v.token), v.line);
    return *x;
  }

  int Integer(const std::string& field, int lo, int hi) const {
    const double x = Number(field);
    if (x != std::floor(x) || x < lo || x > hi) {
      Fail(field, fmt::format("expected an integer in [{}, {}], got {}", lo, hi,
                              values_.at(field).token),
           values_.at(field).line);
    }
    return static_cast<int>(x);
  }

  double Checked(const std::string& field, double lo, bool lo_open) const {
    const double x = Number(field);
    if (lo_open ? !(x > lo) : !(x >= lo)) {
      Fail(field, fmt::format("expected a number {} {}, got {}", lo_open ? ">" : ">=", lo, x),
           values_.at(field).line);
    }
    return x;
  }

  void Fill(BModesBlade* b) const {
    const auto line = [&](const std::string& f) { return values_.at(f).line; };
    // General parameters (User's Guide, "Main input file").
    const int beam_type = Integer("beam_type", 1, 2);
    if (beam_type == 2) {
      Fail("beam_type", "beam_type 2 is a tower: towers cannot be imported, rotorbeam models "
                        "rotor blades (beam_type 1)",
           line("beam_type"));
    }
    b->rot_rpm = Checked("rot_rpm", 0, false);
    b->rpm_mult = Checked("rpm_mult", 0, false);
    b->radius = Checked("radius", 0, true);
    b->hub_rad = Checked("hub_rad", 0, false);
    if (!(b->radius > b->hub_rad)) {
      Fail("radius", fmt::format("expected the tip radius above the hub radius {} m, got {} m",
                                 b->hub_rad, b->radius),
           line("radius"));
    }
    b->precone = Number("precone");
    if (!(std::abs(b->precone) < 90)) {
      Fail("precone", fmt::format("expected a precone within (-90, 90) deg, got {}", b->precone),
           line("precone"));
    }
    b->bl_thp = Number("bl_thp");
    const int hub_conn = Integer("hub_conn", 1, 3);
    if (hub_conn != 1) {
      Fail("hub_conn",
           fmt::format("hub_conn {} ({}) cannot be imported: rotorbeam clamps the blade root "
                       "(hub_conn 1, cantilevered)",
                       hub_conn, hub_conn == 2 ? "free-free" : "axial and torsion constraints only"),
           line("hub_conn"));
    }
    // Blade-tip mass properties.
    b->tip_mass = Checked("tip_mass", 0, false);
    b->cm_loc = Number("cm_loc");
    b->cm_axial = Number("cm_axial");
    b->ixx_tip = Checked("ixx_tip", 0, false);
    b->iyy_tip = Checked("iyy_tip", 0, false);
    b->izz_tip = Checked("izz_tip", 0, false);
    b->ixy_tip = Number("ixy_tip");
    b->izx_tip = Number("izx_tip");
    b->iyz_tip = Number("iyz_tip");
    if (b->tip_mass == 0) {
      for (const char* f : {"cm_loc", "cm_axial", "ixx_tip", "iyy_tip", "izz_tip", "ixy_tip",
                            "izx_tip", "iyz_tip"}) {
        if (Number(f) != 0) {
          Fail(f, fmt::format("expected 0 with tip_mass 0 (a massless tip body with offsets or "
                              "inertia has no rotorbeam equivalent), got {}",
                              Number(f)),
               line(f));
        }
      }
    }
    // Distributed-property identifiers.
    if (Integer("id_mat", 1, 1000) != 1) {
      Fail("id_mat", "expected 1 (isotropic, the only material type of BModes v3)",
           line("id_mat"));
    }
    std::string sec = values_.at("sec_props_file").token;
    if (IsQuoted(sec)) sec = sec.substr(1, sec.size() - 2);
    if (sec.empty()) Fail("sec_props_file", "expected a file name", line("sec_props_file"));
    b->sec_props_file = sec;
    // Property scaling factors: a multiplier that makes a mass or stiffness zero or negative
    // has no meaning; offsets may be scaled by any factor.
    b->sec_mass_mult = Checked("sec_mass_mult", 0, true);
    b->flp_iner_mult = Checked("flp_iner_mult", 0, false);
    b->lag_iner_mult = Checked("lag_iner_mult", 0, false);
    b->flp_stff_mult = Checked("flp_stff_mult", 0, true);
    b->edge_stff_mult = Checked("edge_stff_mult", 0, true);
    b->tor_stff_mult = Checked("tor_stff_mult", 0, true);
    b->axial_stff_mult = Checked("axial_stff_mult", 0, true);
    b->cg_offst_mult = Number("cg_offst_mult");
    b->sc_offst_mult = Number("sc_offst_mult");
    b->tc_offst_mult = Number("tc_offst_mult");
  }

  std::string file_;
  std::map<std::string, Value> values_;
  int el_loc_first_line_ = 0;
};

// Normalized stations (el_loc, sec_loc): from 0 to 1, strictly increasing.
void CheckStations(const std::vector<double>& x, const std::vector<int>& lines,
                   const std::string& file, const std::string& field) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto fail = [&](const std::string& what) {
      throw InputError(file, field, fmt::format("{} (value {} of {})", what, i + 1, x.size()),
                       lines[i]);
    };
    if (i == 0 && x[0] != 0.0) fail(fmt::format("expected the first station at 0 (the blade root), got {}", x[0]));
    if (i + 1 == x.size() && x[i] != 1.0) fail(fmt::format("expected the last station at 1 (the blade tip), got {}", x[i]));
    if (i > 0 && !(x[i] > x[i - 1])) {
      fail(fmt::format("expected stations increasing strictly, got {} after {}", x[i], x[i - 1]));
    }
  }
}

double SnapEnds(double x) {
  if (std::abs(x) <= kEndTol) return 0.0;
  if (std::abs(x - 1.0) <= kEndTol) return 1.0;
  return x;
}

std::vector<BModesSection> ParseSectionFile(const std::string& text, const std::string& file) {
  const std::vector<Line> lines = SplitLines(text);
  const auto fail = [&](const std::string& field, const std::string& what, int line) {
    throw InputError(file, field, what, line);
  };
  int n_secs = -1;
  std::vector<BModesSection> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) {  // line 1: header
    const Line& line = lines[k];
    if (line.tokens.empty()) continue;
    if (n_secs < 0) {
      if (LabelOf(line) != "n_secs") {
        if (ParseNumber(line.tokens[0])) {
          fail("n_secs", "expected the line '<count> n_secs' before the section rows",
               line.number);
        }
        continue;
      }
      const std::optional<double> n = ParseNumber(line.tokens[0]);
      if (!n || *n != std::floor(*n) || *n < 2 || *n > kMaxBmiSections) {
        fail("n_secs", fmt::format("expected an integer in [2, {}], got '{}'", kMaxBmiSections,
                                   line.tokens[0]),
             line.number);
      }
      n_secs = static_cast<int>(*n);
      continue;
    }
    if (line.tokens[0] == kColumns[0]) {  // the column-titles line: the order must be BModes'
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        if (c >= line.tokens.size() || line.tokens[c] != kColumns[c]) {
          fail("columns",
               fmt::format("expected column {} to be {}, got '{}' (the columns must be sec_loc "
                           "str_tw tw_iner mass_den flp_iner edge_iner flp_stff edge_stff "
                           "tor_stff axial_stff cg_offst sc_offst tc_offst)",
                           c + 1, kColumns[c], c < line.tokens.size() ? line.tokens[c] : ""),
               line.number);
        }
      }
      continue;
    }
    if (!ParseNumber(line.tokens[0])) {
      if (!rows.empty() && static_cast<int>(rows.size()) < n_secs) {
        fail("n_secs",
             fmt::format("expected n_secs = {} section rows, got {} before '{}'", n_secs,
                         rows.size(), line.tokens[0]),
             line.number);
      }
      continue;  // units line, notes after the table
    }
    if (static_cast<int>(rows.size()) == n_secs) {
      fail("n_secs", fmt::format("expected n_secs = {} section rows, got more", n_secs),
           line.number);
    }
    std::array<double, 13> v{};
    std::size_t c = 0;
    for (; c < line.tokens.size(); ++c) {
      const std::optional<double> x = ParseNumber(line.tokens[c]);
      if (!x) break;
      if (c == v.size()) {
        fail(std::string(kColumns[0]),
             fmt::format("expected 13 columns in section row {}, got more", rows.size() + 1),
             line.number);
      }
      v[c] = *x;
    }
    if (c < v.size()) {
      fail(std::string(kColumns[c]),
           c < line.tokens.size()
               ? fmt::format("expected a finite number in section row {}, got '{}'",
                             rows.size() + 1, line.tokens[c])
               : fmt::format("missing in section row {} (expected 13 columns, got {})",
                             rows.size() + 1, c),
           line.number);
    }
    BModesSection s;
    s.source = {file, line.number};
    s.sec_loc = SnapEnds(v[0]);
    s.str_tw = v[1];
    s.tw_iner = v[2];
    s.mass_den = v[3];
    s.flp_iner = v[4];
    s.edge_iner = v[5];
    s.flp_stff = v[6];
    s.edge_stff = v[7];
    s.tor_stff = v[8];
    s.axial_stff = v[9];
    s.cg_offst = v[10];
    s.sc_offst = v[11];
    s.tc_offst = v[12];
    const std::size_t row = rows.size() + 1;
    const auto positive = [&](int column, double x, bool strict) {
      if (strict ? !(x > 0) : !(x >= 0)) {
        fail(std::string(kColumns[column]),
             fmt::format("expected {} in section row {}, got {}",
                         strict ? "a positive value" : "a value >= 0", row, x),
             line.number);
      }
    };
    positive(3, s.mass_den, true);
    positive(4, s.flp_iner, false);
    positive(5, s.edge_iner, false);
    for (int col = 6; col <= 9; ++col) positive(col, v[col], true);
    rows.push_back(s);
  }
  if (n_secs < 0) fail("n_secs", "missing: expected a line '<count> n_secs'", 0);
  if (static_cast<int>(rows.size()) != n_secs) {
    fail("n_secs",
         fmt::format("expected n_secs = {} section rows, got {}", n_secs, rows.size()),
         static_cast<int>(lines.size()));
  }
  std::vector<double> loc;
  std::vector<int> at;
  for (const BModesSection& s : rows) {
    loc.push_back(s.sec_loc);
    at.push_back(s.source.line);
  }
  CheckStations(loc, at, file, "sec_loc");
  return rows;
}

BModesBlade Finish(BModesBlade b, const std::string& sec_text, const std::string& sec_file) {
  for (double& x : b.el_loc) x = SnapEnds(x);
  CheckStations(b.el_loc, std::vector<int>(b.el_loc.size(), b.LineOf("el_loc")), b.bmi_file,
                "el_loc");
  b.sections = ParseSectionFile(sec_text, sec_file);
  return b;
}

// Second moments in the section frame of a distribution whose principal axes are turned by
// delta [rad] (right-handed about zeta) from it: a = int xi_p^2, b = int eta_p^2 ->
// (int xi^2, int eta^2, int xi eta).
std::array<double, 3> Rotate(double a, double b, double delta) {
  const double c = std::cos(delta), s = std::sin(delta);
  return {a * c * c + b * s * s, a * s * s + b * c * c, (a - b) * s * c};
}

// Linear interpolation of a column over sec_loc.
double Interpolate(const std::vector<BModesSection>& secs, double x,
                   double BModesSection::*column) {
  std::size_t k = 1;
  while (k + 1 < secs.size() && secs[k].sec_loc < x) ++k;
  const BModesSection& a = secs[k - 1];
  const BModesSection& b = secs[k];
  const double t = (x - a.sec_loc) / (b.sec_loc - a.sec_loc);
  return a.*column + t * (b.*column - a.*column);
}

// The axis twist [deg] at arc length s: linear between the axis points (the el_loc nodes).
double AxisTwist(const std::vector<AxisPoint>& axis, double s) {
  std::size_t k = 1;
  while (k + 1 < axis.size() && axis[k].position.x() < s) ++k;
  const double s0 = axis[k - 1].position.x(), s1 = axis[k].position.x();
  const double t = (s - s0) / (s1 - s0);
  return axis[k - 1].twist_deg + t * (axis[k].twist_deg - axis[k - 1].twist_deg);
}

// The tip body as point masses (rotorbeam's point masses carry no rotary inertia of their own):
// two masses m/6 on each principal axis of the second-moment matrix S = int r r^T dm about the
// c.m., at +-sqrt(3 lambda_k / m), have the body's mass, c.m. and inertia tensor exactly.
std::vector<PointMass> TipPointMasses(const BModesBlade& b, double s_tip) {
  // (zeta, xi, eta) = (z, -y, x) of the tip-section axes; products P_ab = int a b dm.
  const Eigen::Vector3d cm(b.cm_axial, -b.cm_loc, 0.0);
  Eigen::Matrix3d J;
  J << b.izz_tip, b.iyz_tip, -b.izx_tip,  // -P_zeta,xi = iyz; -P_zeta,eta = -izx
      b.iyz_tip, b.iyy_tip, b.ixy_tip,     // -P_xi,eta = ixy
      -b.izx_tip, b.ixy_tip, b.ixx_tip;
  const Eigen::Matrix3d S = 0.5 * J.trace() * Eigen::Matrix3d::Identity() - J;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
  const double scale = std::max(J.cwiseAbs().maxCoeff(), 1e-300);
  if (eig.eigenvalues().minCoeff() < -kInertiaTol * scale) {
    throw InputError(b.bmi_file, "ixx_tip",
                     fmt::format("the tip-mass inertia is not physical (each moment must not "
                                 "exceed the sum of the other two, products bounded): second "
                                 "moments {}, {}, {} kg m^2",
                                 eig.eigenvalues()(0), eig.eigenvalues()(1),
                                 eig.eigenvalues()(2)),
                     b.LineOf("ixx_tip"));
  }
  if (J.isZero(0.0)) return {{s_tip, b.tip_mass, cm}};
  std::vector<PointMass> masses;
  for (int k = 0; k < 3; ++k) {
    const double d = std::sqrt(3.0 * std::max(eig.eigenvalues()(k), 0.0) / b.tip_mass);
    for (double sign : {1.0, -1.0}) {
      masses.push_back({s_tip, b.tip_mass / 6.0, cm + sign * d * eig.eigenvectors().col(k)});
    }
  }
  return masses;
}

// Rotorbeam elements per BModes element: kMinElements over the blade at least, equal parts.
int ElementSplit(const BModesBlade& b) {
  const int nselt = static_cast<int>(b.el_loc.size()) - 1;
  return (kMinElements + nselt - 1) / nselt;
}

std::string Num(double x) { return fmt::format("{}", x == 0.0 ? 0.0 : x); }

std::string YamlQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

}  // namespace

int BModesBlade::LineOf(const std::string& field) const {
  for (const auto& [name, line] : lines) {
    if (name == field) return line;
  }
  return 0;
}

BModesBlade ReadBModesBlade(const std::string& bmi_path) {
  const std::string text = ReadWholeFile(bmi_path, "BModes main input file", "", "", 0);
  BModesBlade b = MainFileParser(bmi_path).Parse(text);
  const std::filesystem::path sec = std::filesystem::path(bmi_path).parent_path() /
                                    std::filesystem::path(b.sec_props_file);
  b.sec_props_file = sec.lexically_normal().string();
  const std::string sec_text = ReadWholeFile(b.sec_props_file, "section-property file",
                                             bmi_path, "sec_props_file",
                                             b.LineOf("sec_props_file"));
  const std::string sec_file = b.sec_props_file;
  return Finish(std::move(b), sec_text, sec_file);
}

BModesBlade ReadBModesBladeString(const std::string& bmi_text, const std::string& bmi_name,
                                  const std::string& sec_props_text) {
  BModesBlade b = MainFileParser(bmi_name).Parse(bmi_text);
  const std::string sec_file = b.sec_props_file;
  return Finish(std::move(b), sec_props_text, sec_file);
}

Case MakeCaseFromBModes(const BModesBlade& b) {
  const double L = b.flexible_length();
  Case c;
  c.name = b.title.empty() ? "bmodes-import" : b.title;
  c.source = b.bmi_file;
  c.rotor.omega = b.rot_rpm * b.rpm_mult * std::numbers::pi / 30.0;
  c.rotor.blades = 1;

  // radius and hub_rad are measured along the coned axis: cone, then the hub offset, then
  // pitch (positive toward feather = leading edge toward -z: rotorbeam pitch = -bl_thp).
  RootStep cone, hub, pitch;
  cone.kind = RootStep::Kind::rotate;
  cone.rotate = RotateAxis::cone;
  cone.angle_deg = b.precone;
  hub.kind = RootStep::Kind::offset;
  hub.offset = Eigen::Vector3d(b.hub_rad, 0, 0);
  pitch.kind = RootStep::Kind::rotate;
  pitch.rotate = RotateAxis::pitch;
  pitch.angle_deg = -b.bl_thp;
  c.root = {cone, hub, pitch};

  // Axis points at BModes' element boundaries, which are mesh nodes, so that they add none;
  // the twist is linear between them. Each BModes element is split into equal rotorbeam
  // elements: BModes' nodes are kept, and the mesh is fine enough to be converged.
  const int split = ElementSplit(b);
  for (std::size_t i = 0; i < b.el_loc.size(); ++i) {
    const double x = b.el_loc[i];
    c.blade.axis.push_back(
        {Eigen::Vector3d(x * L, 0, 0), -Interpolate(b.sections, x, &BModesSection::str_tw)});
    if (i == 0) {
      c.blade.mesh.nodes_s.push_back(0.0);
      continue;
    }
    const double x0 = b.el_loc[i - 1];
    for (int k = 1; k < split; ++k) {
      c.blade.mesh.nodes_s.push_back((x0 + (x - x0) * k / split) * L);
    }
    c.blade.mesh.nodes_s.push_back(x * L);
  }

  for (const BModesSection& sec : b.sections) {
    SectionStation st;
    st.s = sec.sec_loc * L;
    const double frame = AxisTwist(c.blade.axis, st.s) * kDegToRad;
    // Turn of the structural (str_tw) and inertial (tw_iner) principal axes from the section
    // frame; zero where the table's twist is linear between el_loc nodes.
    const double structural = -sec.str_tw * kDegToRad - frame;
    const double inertial = -sec.tw_iner * kDegToRad - frame;
    st.I00 = b.sec_mass_mult * sec.mass_den;
    const auto I = Rotate(b.lag_iner_mult * sec.edge_iner, b.flp_iner_mult * sec.flp_iner,
                          inertial);
    st.I20 = I[0];
    st.I02 = I[1];
    st.I11 = I[2];
    st.GJ = b.tor_stff_mult * sec.tor_stff;
    st.EA = b.axial_stff_mult * sec.axial_stff;
    // Chordwise offsets, positive toward the trailing edge: xi = -offset along the chord.
    // BModes' beam line is the shear-center line: sc_offst only refers the tension center to
    // it, scaled by both multipliers, and the c.g. offset is applied from that line as given
    // (BModes.f90: tc_offst = tc_offst - sc_offst, tc_offst_mult*sc_offst_mult*tc_offst).
    const double e = b.tc_offst_mult * b.sc_offst_mult * (sec.tc_offst - sec.sc_offst);
    const Eigen::Vector2d chord(std::cos(structural), std::sin(structural));
    const Eigen::Vector2d cg = -b.cg_offst_mult * sec.cg_offst * chord;
    st.I10 = st.I00 * cg(0);
    st.I01 = st.I00 * cg(1);
    st.tension_center = -e * chord;
    // BModes' edge_stff is about the shear-center line: its stiffness matrix couples extension
    // and the chordwise curvature by -EA e and takes edge_stff as the whole bending term
    // (Struct.f90, ek(i,j4), ceicss), i.e. int E y^2 dA from that line. rotorbeam's EI_lag is
    // about the tension center, so by the parallel-axis theorem it is edge_stff - EA e^2
    // (docs/bmodes.md, "Bending stiffness"). The offset is chordwise only: flp_stff is kept.
    const double edge_stff = b.edge_stff_mult * sec.edge_stff - st.EA * e * e;
    if (!(edge_stff > 0)) {
      throw InputError(
          sec.source.file, "edge_stff",
          fmt::format("expected more than EA e^2 = {} N m^2 (EA = axial_stff x axial_stff_mult, "
                      "e = (tc_offst - sc_offst) x tc_offst_mult x sc_offst_mult = {} m), got "
                      "{} N m^2 x edge_stff_mult {}: edge_stff is about the shear center, and "
                      "edge_stff - EA e^2, about the tension center, must be positive",
                      st.EA * e * e, e, sec.edge_stff, b.edge_stff_mult),
          sec.source.line);
    }
    const auto EI = Rotate(edge_stff, b.flp_stff_mult * sec.flp_stff, structural);
    st.EI_lag = EI[0];
    st.EI_flap = EI[1];
    st.EI_cross = EI[2];
    // Realizable mass moments (as the case reader demands): the c.g. offset needs
    // I00 * cg^2 <= the second moment about the reference axis.
    const double slack = 1.0 + 1e-12;
    if (st.I10 * st.I10 > st.I00 * st.I20 * slack || st.I01 * st.I01 > st.I00 * st.I02 * slack) {
      throw InputError(sec.source.file, "cg_offst",
                       fmt::format("the c.g. offset {} m (x cg_offst_mult {}) is not realizable "
                                   "with mass_den {} kg/m and edge_iner {} kg m: expected "
                                   "mass_den * offset^2 <= edge_iner",
                                   sec.cg_offst, b.cg_offst_mult, sec.mass_den, sec.edge_iner),
                       sec.source.line);
    }
    c.blade.sections.push_back(st);
  }
  if (b.tip_mass > 0) c.blade.point_masses = TipPointMasses(b, L);
  return c;
}

std::string WriteBModesCaseYaml(const BModesBlade& b, const Case& c) {
  const double L = b.flexible_length();
  const auto at = [&](const char* field) { return fmt::format("line {}", b.LineOf(field)); };
  std::string y;
  y += fmt::format("# Imported by `rotorbeam import-bmodes` from the BModes v3 blade {}\n",
                   b.bmi_file);
  y += fmt::format("# and its section properties {}. The mapping of each field and its signs:\n",
                   b.sec_props_file);
  y += "# docs/bmodes.md. BModes' wind-turbine signs (twist, pitch toward feather; offsets\n"
       "# toward the trailing edge) are turned into rotorbeam's (leading edge up; xi toward the\n"
       "# leading edge). Properties are linear between the section rows (BModes samples each\n"
       "# element at its midpoint) and the modes include Coriolis terms (BModes omits them).\n";
  y += fmt::format("name: {}\n", YamlQuoted(c.name));
  y += "rotor:\n";
  y += fmt::format("  omega: {}  # rad/s: rot_rpm {} rpm ({}) x rpm_mult {} ({})\n",
                   Num(c.rotor.omega), Num(b.rot_rpm), at("rot_rpm"), Num(b.rpm_mult),
                   at("rpm_mult"));
  y += "  blades: 1  # BModes analyses one blade\n";
  y += "root:\n";
  y += fmt::format("  - rotate: cone  # precone {} deg ({}); positive toward the flap side = tip up\n",
                   Num(b.precone), at("precone"));
  y += fmt::format("    angle_deg: {}\n", Num(c.root[0].angle_deg));
  y += fmt::format("  - offset: [{}, 0, 0]  # hub radius hub_rad {} m ({}), along the coned axis\n",
                   Num(c.root[1].offset.x()), Num(b.hub_rad), at("hub_rad"));
  y += fmt::format("  - rotate: pitch  # -bl_thp: bl_thp {} deg ({}) is positive toward feather\n",
                   Num(b.bl_thp), at("bl_thp"));
  y += fmt::format("    angle_deg: {}\n", Num(c.root[2].angle_deg));
  y += "blade:\n";
  y += fmt::format("  # flexible length {} m = tip radius {} m ({}) - hub radius {} m\n", Num(L),
                   Num(b.radius), at("radius"), Num(b.hub_rad));
  y += fmt::format("  axis:  # at the element boundaries el_loc x {} m; twist_deg = -str_tw\n",
                   Num(L));
  y += "         # (interpolated in the section table), linear in between\n";
  for (std::size_t i = 0; i < c.blade.axis.size(); ++i) {
    const AxisPoint& p = c.blade.axis[i];
    y += fmt::format("    - {{ x: {}, y: 0, z: 0, twist_deg: {} }}  # el_loc {}\n",
                     Num(p.position.x()), Num(p.twist_deg), Num(b.el_loc[i]));
  }
  y += fmt::format(
      "  sections:  # one per row of {}: s = sec_loc x {} m; I00 = mass_den x sec_mass_mult {};\n"
      "             # I20/I02 = edge_iner x lag_iner_mult {} / flp_iner x flp_iner_mult {}, and\n"
      "             # EI_lag/EI_flap = edge_stff x {} - EA e^2 / flp_stff x {}, turned into the\n"
      "             # section frame (I11, EI_cross) where tw_iner or str_tw differ from the axis\n"
      "             # twist; GJ = tor_stff x {}; EA = axial_stff x {}. The axis is BModes' beam\n"
      "             # line, the shear-center line: I10 = I00 x (-cg_offst x {}), tension_center\n"
      "             # xi = -e, e = (tc_offst - sc_offst) x sc_offst_mult {} x tc_offst_mult {}\n"
      "             # (BModes' edge_stff is about the shear center, EI_lag about the tension\n"
      "             # center)\n",
      b.sec_props_file, Num(L), Num(b.sec_mass_mult), Num(b.lag_iner_mult), Num(b.flp_iner_mult),
      Num(b.edge_stff_mult), Num(b.flp_stff_mult), Num(b.tor_stff_mult), Num(b.axial_stff_mult),
      Num(b.cg_offst_mult), Num(b.sc_offst_mult), Num(b.tc_offst_mult));
  for (std::size_t i = 0; i < c.blade.sections.size(); ++i) {
    const SectionStation& s = c.blade.sections[i];
    const BModesSection& r = b.sections[i];
    y += fmt::format("    # line {}: sec_loc {}, str_tw {} deg, tw_iner {} deg\n", r.source.line,
                     Num(r.sec_loc), Num(r.str_tw), Num(r.tw_iner));
    y += fmt::format(
        "    - {{ s: {}, I00: {}, I10: {}, I01: {}, I20: {}, I02: {}, I11: {}, EA: {}, "
        "EI_flap: {}, EI_lag: {}, EI_cross: {}, GJ: {}, tension_center: [{}, {}] }}\n",
        Num(s.s), Num(s.I00), Num(s.I10), Num(s.I01), Num(s.I20), Num(s.I02), Num(s.I11),
        Num(s.EA), Num(s.EI_flap), Num(s.EI_lag), Num(s.EI_cross), Num(s.GJ),
        Num(s.tension_center(0)), Num(s.tension_center(1)));
  }
  if (!c.blade.point_masses.empty()) {
    y += fmt::format(
        "  # tip mass {} kg ({}) at the tip, c.m. at zeta = cm_axial {} m, xi = -cm_loc {} m;\n"
        "  # its inertia (ixx {}, iyy {}, izz {}, ixy {}, izx {}, iyz {} kg m^2) as pairs of\n"
        "  # point masses on its principal axes (same mass, c.m. and inertia tensor)\n",
        Num(b.tip_mass), at("tip_mass"), Num(b.cm_axial), Num(-b.cm_loc), Num(b.ixx_tip),
        Num(b.iyy_tip), Num(b.izz_tip), Num(b.ixy_tip), Num(b.izx_tip), Num(b.iyz_tip));
    y += "  point_masses:\n";
    for (const PointMass& pm : c.blade.point_masses) {
      y += fmt::format("    - {{ s: {}, mass: {}, offset: [{}, {}, {}] }}\n", Num(pm.s),
                       Num(pm.mass), Num(pm.offset(0)), Num(pm.offset(1)), Num(pm.offset(2)));
    }
  }
  y += "  mesh:\n";
  y += fmt::format("    nodes_s: [");
  for (std::size_t i = 0; i < c.blade.mesh.nodes_s.size(); ++i) {
    y += (i ? ", " : "") + Num(c.blade.mesh.nodes_s[i]);
  }
  y += fmt::format("]  # el_loc x {} m, each of the nselt {} ({}) elements split into {}\n",
                   Num(L), b.el_loc.size() - 1, at("nselt"), ElementSplit(b));
  y += "model:\n";
  y += "  shape_functions: complemented\n";
  y += "  geometric_stiffness: true\n";
  return y;
}

BModesImport ImportBModes(const std::string& bmi_path, const std::string& case_name) {
  BModesImport out;
  out.blade = ReadBModesBlade(bmi_path);
  out.yaml = WriteBModesCaseYaml(out.blade, MakeCaseFromBModes(out.blade));
  try {
    out.c = ReadCaseString(out.yaml, case_name);
    BuildModel(out.c);
  } catch (const InputError& e) {
    throw InputError(bmi_path, "", fmt::format("the imported case is not valid: {}", e.what()));
  }
  return out;
}

}  // namespace rotorbeam
