#include "bindings.hpp"

namespace tactus::python {

void bind_io(py::module_& m) { (void)m; }

}  // namespace tactus::python
