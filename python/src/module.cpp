// tactus._core: the pybind11 extension behind the Python package (python/tactus/). The pure-Python
// modules re-export what is bound here under the documented names (docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Tactus's C++ core (engine and algorithms); use it through the package `tactus`.";
  tactus::python::bind_errors(m);
  tactus::python::bind_world(m);
  tactus::python::bind_algorithms(m);
  tactus::python::bind_tactile(m);
  tactus::python::bind_localization(m);
  tactus::python::bind_tasks(m);
  tactus::python::bind_io(m);
}
