# The Python package `tactus`: the pure-Python files of python/tactus/ plus the pybind11 extension
# tactus._core (python/src/*.cpp), laid out in ${CMAKE_CURRENT_BINARY_DIR}/tactus at build time so
# that `PYTHONPATH=build/release/python python -c "import tactus"` works without installing.
# The interpreter is the project's .venv (scripts/setup.sh) unless Python_EXECUTABLE is given
# (the Makefile passes it; scikit-build-core sets it for `pip install .`).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS "${CMAKE_SOURCE_DIR}/.venv/bin/python")
  set(Python_EXECUTABLE "${CMAKE_SOURCE_DIR}/.venv/bin/python")
endif()
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT DEFINED pybind11_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_cmakedir OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE pybind11_rc ERROR_QUIET)
  if(NOT pybind11_rc EQUAL 0)
    message(FATAL_ERROR "TACTUS_BUILD_PYTHON: ${Python_EXECUTABLE} has no pybind11; run scripts/setup.sh "
                        "(it makes .venv), pass -DPython_EXECUTABLE=.venv/bin/python, or configure with "
                        "-DTACTUS_BUILD_PYTHON=OFF")
  endif()
  set(pybind11_DIR "${pybind11_cmakedir}")
endif()
find_package(pybind11 3 CONFIG REQUIRED)

set(TACTUS_PY_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/tactus")

file(GLOB TACTUS_PY_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# No link-time optimization: the module links the big static libraries, and LTO would redo their work.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_core ${TACTUS_PY_BINDINGS})
if(TACTUS_USE_UNITY)
  # to_python is file-local in bind_localization.cpp and bind_tasks.cpp alike.
  set_source_files_properties(src/bind_tasks.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
tactus_pch(_core ${TACTUS_PCH_ENGINE} pybind11/pybind11.h pybind11/stl.h pybind11/numpy.h pybind11/eigen.h)
target_link_libraries(_core PRIVATE tactus_engine tactus_warnings)
if(TACTUS_BUILD_APP)
  target_link_libraries(_core PRIVATE tactus_render)
  target_compile_definitions(_core PRIVATE TACTUS_HAVE_RENDER=1)
endif()
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${TACTUS_PY_PACKAGE_DIR}")

# The .py files are copied (not linked) next to the extension whenever they change.
file(GLOB_RECURSE TACTUS_PY_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tactus
     ${CMAKE_CURRENT_SOURCE_DIR}/tactus/*.py)
set(TACTUS_PY_COPIES "")
foreach(f ${TACTUS_PY_SOURCES})
  add_custom_command(OUTPUT "${TACTUS_PY_PACKAGE_DIR}/${f}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/tactus/${f}"
                             "${TACTUS_PY_PACKAGE_DIR}/${f}"
                     DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tactus/${f}" VERBATIM)
  list(APPEND TACTUS_PY_COPIES "${TACTUS_PY_PACKAGE_DIR}/${f}")
endforeach()
add_custom_target(tactus_python ALL DEPENDS ${TACTUS_PY_COPIES} _core)

# `pip install .` (scikit-build-core, pyproject.toml): the package with its extension and the
# assets it loads scenes and objects from (tactus/__init__.py points TACTUS_ASSETS_DIR there).
if(SKBUILD)
  # (the .py files come from pyproject.toml's wheel.packages)
  install(TARGETS _core LIBRARY DESTINATION tactus)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION tactus/assets)
endif()

# One ctest test per pytest file (label `python`), with the venv's interpreter and the build's package.
if(TACTUS_BUILD_TESTS)
  file(GLOB TACTUS_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
  foreach(t ${TACTUS_PY_TESTS})
    get_filename_component(stem ${t} NAME_WE)
    add_test(NAME python_${stem}
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/python)
    set_tests_properties(python_${stem} PROPERTIES LABELS "python" COST 60
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TACTUS_HEADLESS_BIN=$<TARGET_FILE:tactus-headless>;TACTUS_TEST_DATA_DIR=${CMAKE_SOURCE_DIR}/tests/data")
  endforeach()
endif()
