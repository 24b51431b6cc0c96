#include "algorithms/common/error.hpp"
#include "bindings.hpp"
#include "engine/io/csv.hpp"

namespace tactus::python {

namespace {
// Numbers as the CLI prints its allowed ranges.
std::string fmt(double v) { return io::format_number(v); }
}  // namespace

void value_error(const std::string& message) { throw py::value_error(message); }

double checked_number(const std::string& where, const std::string& name, double v, double lo, double hi) {
  if (!std::isfinite(v)) value_error(where + ": " + name + ": '" + fmt(v) + "' is not a number; allowed: " + fmt(lo) + " .. " + fmt(hi));
  if (v < lo || v > hi) value_error(where + ": " + name + ": '" + fmt(v) + "' is out of range; allowed: " + fmt(lo) + " .. " + fmt(hi));
  return v;
}

long long checked_integer(const std::string& where, const std::string& name, long long v, long long lo,
                          long long hi) {
  if (v < lo || v > hi) {
    value_error(where + ": " + name + ": '" + std::to_string(v) + "' is out of range; allowed: " + std::to_string(lo) +
                " .. " + std::to_string(hi));
  }
  return v;
}

void bind_errors(py::module_& m) {
  // The engine's InputError (a bad file, argument or parameter; the CLI exits 2 with the same
  // message) becomes ValueError; anything else keeps pybind11's default (RuntimeError).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  (void)m;
}

}  // namespace tactus::python
