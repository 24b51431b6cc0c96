#include "bindings.hpp"

namespace tactus::python {

void bind_tasks(py::module_& m) { (void)m; }

}  // namespace tactus::python
