// nlohmann::json -> Python, through the json module: the objects are exactly those that
// json.load gives for the CLI's --json file (the same dump, the same parser).

#include "bindings.h"

namespace rotorbeam::python {

py::object ToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace rotorbeam::python
