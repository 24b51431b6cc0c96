#include "bindings.hpp"

namespace tactus::python {

void bind_localization(py::module_& m) { (void)m; }

}  // namespace tactus::python
