// Compiles the test programs' shared precompiled header (CMake TACTUS_PCH); holds no tests.
