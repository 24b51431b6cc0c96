// The allocation counter of the DMP tests (malloc interposed for the calling thread), built into
// this program too rather than copied.
#include "tests/algorithms/dmp/allocation_counter.cpp"  // NOLINT(bugprone-suspicious-include)
