// rotorbeam._core: the compiled part of the Python package `rotorbeam` (see its
// __init__.py, which re-exports everything users call).

#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "rotorbeam._core: bindings of the rotorbeam C++ library (use the package `rotorbeam`).";
  rotorbeam::python::RegisterErrors(m);
  rotorbeam::python::RegisterCase(m);
  rotorbeam::python::RegisterEquilibrium(m);
  rotorbeam::python::RegisterModes(m);
  rotorbeam::python::RegisterCampbell(m);
  rotorbeam::python::RegisterSimulation(m);
  rotorbeam::python::RegisterSweep(m);
  rotorbeam::python::RegisterStability(m);
}
