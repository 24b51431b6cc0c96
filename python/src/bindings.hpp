#pragma once
// The pieces of the extension tactus._core. Each bind_*() lives in its own bind_*.cpp and adds its
// classes and functions to the module (or to a submodule of it); module.cpp calls them in order.
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

namespace tactus::python {

namespace py = pybind11;

void bind_errors(py::module_& m);        // bind_errors.cpp: InputError -> ValueError
void bind_world(py::module_& m);         // bind_world.cpp: Scene, World, Gripper, Body, TactileFrame, grasp
void bind_algorithms(py::module_& m);    // bind_algorithms.cpp: dmp, reps
void bind_localization(py::module_& m);  // bind_localization.cpp: localization fit / infer / cv
void bind_tasks(py::module_& m);         // bind_tasks.cpp: skill build, learn
void bind_tactile(py::module_& m);       // bind_tactile.cpp: similarity, normalization, alignment, PCA, phases, DTW
void bind_io(py::module_& m);            // bind_io.cpp: recordings, grasp datasets

// Argument checks before values reach C++, worded like the CLI's ("NAME: 'V' is out of range;
// allowed: LO .. HI"), raised as ValueError.
[[noreturn]] void value_error(const std::string& message);
double checked_number(const std::string& where, const std::string& name, double v, double lo, double hi);
long long checked_integer(const std::string& where, const std::string& name, long long v, long long lo,
                          long long hi);

}  // namespace tactus::python
