// Case (io/case_reader.h) and Model (mbs/model.h) in Python.

#include <cmath>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/io/bmodes_import.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/analysis/blade_system.h"

namespace rotorbeam::python {
namespace {

// InputError keeps its formatted message only; for a case given as a dict the position in
// the generated YAML text means nothing to the user, so the message is re-made without it.
// The prefix is InputError's own format (input_error.h).
InputError WithoutPosition(const InputError& e) {
  std::string prefix = e.file().empty() ? "<case>" : e.file();
  if (e.line() > 0) prefix += ":" + std::to_string(e.line());
  if (e.line() > 0 && e.column() > 0) prefix += ":" + std::to_string(e.column());
  prefix += ": " + (e.key_path().empty() ? std::string("(document)") : e.key_path()) + ": ";
  const std::string what = e.what();
  const std::string expected = what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
  return InputError(e.file(), e.key_path(), expected);
}

// ---- Case -> the dict of its YAML schema (docs/case-file.md): every value written out,
// so that case_from_dict(c.to_dict()) is the same case.

py::list List(const Eigen::VectorXd& v) {
  py::list out;
  for (Eigen::Index i = 0; i < v.size(); ++i) out.append(v(i));
  return out;
}

py::list Points(const std::vector<std::pair<double, double>>& table) {
  py::list out;
  for (const auto& [a, b] : table) out.append(py::make_tuple(a, b));
  return out;
}

py::dict TimeFunctionDict(const TimeFunction& f) {
  py::dict d;
  switch (f.type) {
    case TimeFunction::Type::constant: break;
    case TimeFunction::Type::step: d["start"] = f.start; break;
    case TimeFunction::Type::pulse:
      d["start"] = f.start;
      d["duration"] = f.duration;
      break;
    case TimeFunction::Type::table: d["points"] = Points(f.table); break;
  }
  d["type"] = NameOf(f.type);
  return d;
}

py::dict RotorDict(const Rotor& r) {
  py::dict d;
  d["omega"] = r.omega;
  d["blades"] = r.blades;
  d["gravity"] = List(r.gravity);
  const OmegaProfile& p = r.omega_profile;
  if (p.type == OmegaProfile::Type::smooth_ramp) {
    d["omega_profile"] = py::dict(py::arg("type") = NameOf(p.type), py::arg("omega") = p.omega,
                                  py::arg("duration") = p.duration);
  } else if (p.type == OmegaProfile::Type::table) {
    d["omega_profile"] = py::dict(py::arg("type") = NameOf(p.type), py::arg("points") = Points(p.table));
  }
  return d;
}

py::dict RootStepDict(const RootStep& s) {
  py::dict d;
  switch (s.kind) {
    case RootStep::Kind::offset: d["offset"] = List(s.offset); break;
    case RootStep::Kind::hinge:
      d["hinge"] = NameOf(s.hinge);
      d["stiffness"] = s.stiffness;
      d["damping"] = s.damping;
      d["neutral_deg"] = s.neutral_deg;
      break;
    case RootStep::Kind::rotate:
      d["rotate"] = NameOf(s.rotate);
      d["angle_deg"] = s.angle_deg;
      break;
    case RootStep::Kind::rigid_body: {
      py::list inertia;
      for (int i = 0; i < 3; ++i) inertia.append(List(s.rigid_body.inertia.row(i).transpose()));
      d["rigid_body"] = py::dict(py::arg("mass") = s.rigid_body.mass,
                                 py::arg("cg") = List(s.rigid_body.cg),
                                 py::arg("inertia") = inertia);
      break;
    }
  }
  if (!s.name.empty()) d["name"] = s.name;
  return d;
}

py::dict MarkerDict(const MarkerSpec& m, const std::vector<RootStep>& root) {
  switch (m.body) {
    case MarkerSpec::Body::hub: return py::dict(py::arg("body") = "hub", py::arg("point") = List(m.point));
    case MarkerSpec::Body::chain:
      return py::dict(py::arg("body") = root[m.root_step].name, py::arg("point") = List(m.point));
    case MarkerSpec::Body::blade: break;
  }
  return py::dict(py::arg("body") = "blade", py::arg("s") = m.s, py::arg("offset") = List(m.offset));
}

py::dict ForceElementDict(const ForceElementSpec& f, const std::vector<RootStep>& root) {
  py::dict d;
  d["name"] = f.name;
  d["from"] = MarkerDict(f.from, root);
  d["to"] = MarkerDict(f.to, root);
  d["type"] = NameOf(f.type);
  if (f.type == ForceElementSpec::Type::bushing) {
    d["stiffness"] = List(f.stiffness);
    d["damping"] = List(f.damping6);
    return d;
  }
  const auto law = [&d](const ForceLawSpec& l, const char* coefficient, const char* table) {
    if (l.table.empty()) {
      d[coefficient] = l.coefficient;
    } else {
      d[table] = Points(l.table);
    }
  };
  law(f.elastic, "stiffness", "force_table");
  law(f.damping, "damping", "damping_table");
  if (f.free_length_reference) {
    d["free_length"] = "reference";
  } else {
    d["free_length"] = f.free_length;
  }
  return d;
}

py::dict SectionDict(const SectionStation& st) {
  py::dict d;
  d["s"] = st.s;
  d["I00"] = st.I00;
  d["I10"] = st.I10;
  d["I01"] = st.I01;
  d["I20"] = st.I20;
  d["I02"] = st.I02;
  d["I11"] = st.I11;
  d["EA"] = st.EA;
  d["EI_flap"] = st.EI_flap;
  d["EI_lag"] = st.EI_lag;
  d["EI_cross"] = st.EI_cross;
  d["GJ"] = st.GJ;
  d["tension_center"] = List(st.tension_center);
  d["shear_center"] = List(st.shear_center);
  d["EA_polar"] = st.EA_polar;
  d["GA"] = List(st.GA);
  return d;
}

py::dict BladeDict(const BladeSpec& b) {
  py::list axis, sections, masses, loads;
  for (const AxisPoint& p : b.axis) {
    axis.append(py::dict(py::arg("x") = p.position(0), py::arg("y") = p.position(1),
                         py::arg("z") = p.position(2), py::arg("twist_deg") = p.twist_deg));
  }
  for (const SectionStation& st : b.sections) sections.append(SectionDict(st));
  for (const PointMass& pm : b.point_masses) {
    masses.append(py::dict(py::arg("s") = pm.s, py::arg("mass") = pm.mass,
                           py::arg("offset") = List(pm.offset)));
  }
  for (const ExternalLoad& l : b.loads) {
    loads.append(py::dict(py::arg("s") = l.s, py::arg("force") = List(l.force),
                          py::arg("moment") = List(l.moment),
                          py::arg("time") = TimeFunctionDict(l.time)));
  }
  py::dict mesh;
  if (b.mesh.nodes_s.empty()) {
    mesh["elements"] = b.mesh.elements;
  } else {
    mesh["nodes_s"] = b.mesh.nodes_s;
  }
  py::dict d;
  d["axis"] = axis;
  d["sections"] = sections;
  d["point_masses"] = masses;
  d["loads"] = loads;
  d["mesh"] = mesh;
  return d;
}

py::dict ModelDict(const ModelOptions& m) {
  py::dict damping;
  switch (m.structural_damping.type) {
    case StructuralDampingSpec::Type::none: break;
    case StructuralDampingSpec::Type::stiffness_proportional:
      damping["beta"] = m.structural_damping.beta;
      break;
    case StructuralDampingSpec::Type::modal:
      damping["ratios"] = m.structural_damping.ratios;
      break;
  }
  damping["type"] = NameOf(m.structural_damping.type);
  py::dict d;
  d["shape_functions"] = ToString(m.shape_functions);
  d["geometric_stiffness"] = m.geometric_stiffness;
  d["structural_damping"] = damping;
  return d;
}

// hub.support: each direction's mass (or inertia), stiffness and damping.
py::dict HubDict(const std::vector<SupportAxisSpec>& support) {
  py::dict directions;
  for (const SupportAxisSpec& a : support) {
    py::dict x;
    x[IsRotation(a.direction) ? "inertia" : "mass"] = a.inertia;
    x["stiffness"] = a.stiffness;
    x["damping"] = a.damping;
    directions[py::str(std::string(NameOf(a.direction)))] = x;
  }
  py::dict d;
  d["support"] = directions;
  return d;
}

// rotor.blade_changes: each set value from its YAML text, as JSON reads it (numbers, lists of
// them), else as the text (a name).
py::list BladeChangesList(const std::vector<BladeChange>& changes) {
  const py::object loads = py::module_::import("json").attr("loads");
  py::list out;
  for (const BladeChange& change : changes) {
    py::dict set;
    for (const auto& [path, text] : change.set) {
      py::object value;
      try {
        value = loads(text);
      } catch (const py::error_already_set&) {
        value = py::str(text);
      }
      set[py::str(path)] = value;
    }
    py::dict d;
    d["blade"] = change.blade + 1;
    d["set"] = set;
    out.append(d);
  }
  return out;
}

py::dict CaseDict(const Case& c) {
  py::list root;
  for (const RootStep& s : c.root) root.append(RootStepDict(s));
  py::dict d;
  d["name"] = c.name;
  d["rotor"] = RotorDict(c.rotor);
  if (!c.blade_changes.empty()) d["rotor"]["blade_changes"] = BladeChangesList(c.blade_changes);
  if (!c.support.empty()) d["hub"] = HubDict(c.support);
  d["root"] = root;
  d["blade"] = BladeDict(c.blade);
  py::list elements;
  for (const ForceElementSpec& f : c.force_elements) elements.append(ForceElementDict(f, c.root));
  d["force_elements"] = elements;
  d["model"] = ModelDict(c.model);
  return d;
}

}  // namespace

Case WithOverrides(const Case& c, std::optional<double> omega,
                   const std::optional<std::string>& shape_functions) {
  Case out = c;
  if (omega) {
    if (!std::isfinite(*omega) || *omega < 0 || *omega > 1e6) {
      BadArgument("omega",
                  "expected a rotor speed from 0 to 1e6 rad/s, got " + std::to_string(*omega));
    }
    out.rotor.omega = *omega;
  }
  if (shape_functions) {
    const std::optional<ShapeFunctions> sf = ParseShapeFunctions(*shape_functions);
    if (!sf) {
      BadArgument("shape_functions",
                  "expected 'complemented' or 'translational', got '" + *shape_functions + "'");
    }
    out.model.shape_functions = *sf;
  }
  return out;
}

void RegisterCase(py::module_& m) {
  py::class_<Case>(m, "Case",
                   "A validated case: the data of one case file (docs/case-file.md).\n\n"
                   "Made by load_case(path) or case_from_dict(d); the analyses take it as is\n"
                   "and apply their own overrides (omega=, shape_functions=) to a copy.")
      .def_readonly("name", &Case::name, "free-text name of the case")
      .def_readonly("source", &Case::source, "the file it was read from ('<dict>' for a dict)")
      .def_property_readonly("omega", [](const Case& c) { return c.rotor.omega; },
                             "rotor.omega: the default rotor speed [rad/s]")
      .def_property_readonly("blades", [](const Case& c) { return c.rotor.blades; },
                             "rotor.blades: the number of blades")
      .def_property_readonly(
          "gravity", [](const Case& c) { return Eigen::Vector3d(c.rotor.gravity); },
          "rotor.gravity [m/s^2] in the inertial frame")
      .def_property_readonly(
          "shape_functions", [](const Case& c) { return ToString(c.model.shape_functions); },
          "model.shape_functions: 'complemented' or 'translational'")
      .def_property_readonly("geometric_stiffness",
                             [](const Case& c) { return c.model.geometric_stiffness; },
                             "model.geometric_stiffness")
      .def_property_readonly(
          "section_count", [](const Case& c) { return c.blade.sections.size(); },
          "the number of section stations in blade.sections")
      .def("with_options", &WithOverrides, py::arg("omega") = py::none(),
           py::arg("shape_functions") = py::none(),
           "A copy with rotor.omega [rad/s] and/or model.shape_functions replaced, as the\n"
           "CLI's --omega and --shape-functions do.")
      .def("to_dict", &CaseDict,
           "The case as a dict of the case-file schema, every value written out (defaults\n"
           "included): case_from_dict(c.to_dict()) is the same case. Edit it for parameter\n"
           "studies, e.g. d['blade']['sections'][0]['GJ'] *= 2.")
      .def("__repr__", [](const Case& c) {
        return "<rotorbeam.Case '" + c.name + "' from " + c.source + ": omega " +
               std::to_string(c.rotor.omega) + " rad/s, " + std::to_string(c.rotor.blades) +
               " blade(s), " + std::to_string(c.blade.sections.size()) + " sections>";
      });

  m.def(
      "import_bmodes",
      [](const std::string& bmi_path, const std::optional<std::string>& out) {
        // Without `out` the case has no file of its own: its provenance names the text made
        // from the BModes file, not the BModes file itself.
        const BModesImport imported =
            ImportBModes(bmi_path, out ? *out : bmi_path + " (generated case)");
        if (out) WriteFileAtomically(*out, imported.yaml);
        return imported.c;
      },
      py::arg("bmi_path"), py::arg("out") = py::none(),
      "The rotorbeam case of a BModes v3 blade file (`rotorbeam import-bmodes`,\n"
      "docs/bmodes.md): read, converted and checked as the CLI does. With `out`, also writes\n"
      "the case file there, each value commented with its BModes source. Raises InputError\n"
      "(file, line, field) for what the import cannot represent.");
  m.def("load_case", &ReadCaseFile, py::arg("path"),
        "Reads and validates a case file (YAML, docs/case-file.md).\n\n"
        "Raises InputError (file, line:column, key path and what was expected) for a bad case.");
  m.def(
      "_case_from_yaml",
      [](const std::string& text, const std::string& source, bool positions) {
        try {
          return ReadCaseString(text, source);
        } catch (const InputError& e) {
          if (positions) throw;
          throw WithoutPosition(e);
        }
      },
      py::arg("text"), py::arg("source"), py::arg("positions") = true,
      "Reads a case from YAML text (used by case_from_dict); without positions, errors carry\n"
      "no line and column.");

  py::class_<Model, std::shared_ptr<Model>>(
      m, "Model",
      "The discretized blade (mbs/model.h), built once from a case: mesh, elements, DOF map,\n"
      "root chain. Free DOFs z (the order of mode shapes and of the linearized matrices) are\n"
      "the flexible DOFs (the full blade DOFs less the clamped root node) followed by the hinge\n"
      "angles. Full blade DOFs: node i's 6 (3 translations, 3 rotations, floating frame) at\n"
      "10*i, element e's 4 differential DOFs at 10*e + 6; expand_to_full maps z to them.")
      .def_readonly("name", &Model::name, "the case name")
      .def_property_readonly("element_count", &Model::element_count, "number of beam elements")
      .def_property_readonly("node_s", [](const Model& mo) { return mo.node_s; },
                             "arc length of each node [m]")
      .def_property_readonly("full_dofs", &Model::full_dofs, "blade DOFs, root node included")
      .def_property_readonly("flexible_dofs", &Model::flexible_dofs, "full DOFs less the root's 6")
      .def_property_readonly("free_dofs", &Model::free_dofs,
                             "size of z: flexible DOFs and hinge angles")
      .def_property_readonly("hinge_count", &Model::hinge_count, "hinges of the root chain")
      .def_property_readonly("hinge_names",
                             [](const Model& mo) {
                               std::vector<std::string> names;
                               for (const ChainHinge& h : mo.chain.hinges) names.push_back(h.name);
                               return names;
                             },
                             "hinge names in z order: flap, lag, pitch (a second of a kind: flap_2)")
      .def_property_readonly("blade_count", &Model::blade_count, "blades of the rotor")
      .def_readonly("blade_mass", &Model::blade_mass, "[kg], sections and point masses")
      .def_readonly("axis_length", &Model::axis_length, "arc length of the reference axis [m]")
      .def_property_readonly("R_HF", [](const Model& mo) { return Eigen::Matrix3d(mo.R_HF); },
                             "orientation of the floating frame in the hub frame (hinges at 0)")
      .def_property_readonly("p_HF", [](const Model& mo) { return Eigen::Vector3d(mo.p_HF); },
                             "origin of the floating frame in the hub frame [m]")
      .def(
          "expand_to_full",
          [](const Model& mo, const Eigen::VectorXd& z) {
            if (z.size() != mo.free_dofs()) {
              BadArgument("z", "expected a vector of free_dofs = " +
                                   std::to_string(mo.free_dofs()) + " values, got " +
                                   std::to_string(z.size()));
            }
            return ExpandToFull(mo, z);
          },
          py::arg("z"), "free DOFs z -> full blade DOF vector (root node zero)")
      .def("__repr__", [](const Model& mo) {
        return "<rotorbeam.Model '" + mo.name + "': " + std::to_string(mo.element_count()) +
               " elements, " + std::to_string(mo.free_dofs()) + " free DOFs>";
      });

  m.def(
      "build_model", [](const Case& c) { return std::make_shared<Model>(BuildModel(c)); },
      py::arg("case"),
      "Discretizes a case (BuildModel). Raises InputError for what the reader cannot know.");
}

}  // namespace rotorbeam::python
