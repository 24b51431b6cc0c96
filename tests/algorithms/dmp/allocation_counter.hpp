#pragma once
// Counts heap allocations (malloc and friends, which Eigen and operator new end in) made by the
// calling thread between start() and stop(). Interposes glibc's malloc; unavailable under
// sanitizers, which interpose it themselves.
#include <cstddef>

namespace tactus::test {

class AllocationCounter {
 public:
  static bool available();
  void start();
  // Allocations by this thread since start().
  std::size_t stop();
};

}  // namespace tactus::test
