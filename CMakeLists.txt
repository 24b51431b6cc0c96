cmake_minimum_required(VERSION 3.25)
project(tactus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the Python module (python/) links the same static
# libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
# Precompiled headers for the third-party headers most files include (Eigen, nlohmann::json,
# Bullet, GoogleTest, ImGui, pybind11): parsing them was 2 to 7 s of CPU in every file that
# includes them (docs/hardening.md, "Build and suite time").
option(TACTUS_PCH "Precompile the heavy third-party headers" ON)
# Unity builds: the files of a target compiled TACTUS_UNITY_BATCH at a time as one translation unit,
# so the templates they share (Eigen, json, GoogleTest, pybind11) are instantiated and optimized once
# per batch instead of once per file. Off in sanitizer and fuzz builds.
option(TACTUS_UNITY "Compile each target's sources in batches (CMAKE_UNITY_BUILD)" ON)
set(TACTUS_UNITY_BATCH 16 CACHE STRING "Source files per unity batch")
if(CCACHE_PROGRAM)
  # ccache caches files built with a precompiled header only with this sloppiness.
  set(tactus_launcher ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${tactus_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${tactus_launcher})
endif()
# tactus_pch(target header...): precompile these headers for the target's C++ files.
function(tactus_pch target)
  if(TACTUS_USE_PCH)
    list(TRANSFORM ARGN PREPEND "<")
    list(TRANSFORM ARGN APPEND ">")
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
set(TACTUS_PCH_STD string vector optional memory functional algorithm cmath filesystem stdexcept)
set(TACTUS_PCH_ENGINE ${TACTUS_PCH_STD} Eigen/Core Eigen/Geometry nlohmann/json.hpp btBulletDynamicsCommon.h)

# TACTUS_SANITIZE: empty, "address" (ASan + UBSan) or "thread" (TSan).
# Test programs the ASan build leaves out (label no-asan there) to keep CI within its time limit;
# their modules are covered under ASan by other programs (docs/hardening.md has which).
set(TACTUS_ASAN_SKIP "tactus_tests_algorithms_localization;tactus_tests_algorithms_tactile;tactus_tests_engine_grasp_dataset;tactus_tests_engine_plot_png;tactus_tests_cli_dmp_reps;tactus_tests_cli_reproduce"
    CACHE STRING "Test programs not built or run in the ASan stage")
# Sanitizer builds: programs whose work runs in another process (the CLI tests run tactus-headless)
# or on tiny inputs (the corpus replays) are compiled at -O0, 3 to 8 times cheaper than -O1 per
# file. Not the in-process test programs: their -O0 copies of Eigen's out-of-line templates would
# be the ones the linker keeps, and the libraries would run them.
set(TACTUS_SANITIZE_O0_REGEX "^(tactus_tests_cli_(bad_input|faults|foundation|localize|scraping)|fuzz_[a-z_]+)$"
    CACHE STRING "Targets compiled at -O0 in sanitizer builds (regular expression)")
set(TACTUS_GTEST_EXCLUDE "" CACHE STRING
    "Tests (GoogleTest filter patterns joined by ':') the one-process test programs leave out (the sanitizer stages set it)")
set(TACTUS_SANITIZE "" CACHE STRING "Sanitizer build: '', 'address' or 'thread'")
if(TACTUS_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(TACTUS_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT TACTUS_SANITIZE STREQUAL "")
  message(FATAL_ERROR "TACTUS_SANITIZE must be '', 'address' or 'thread', got '${TACTUS_SANITIZE}'")
endif()

option(TACTUS_BUILD_APP "Build the desktop app and the renderer" ON)
option(TACTUS_BUILD_TESTS "Build the tests" ON)
option(TACTUS_BUILD_BENCH "Build the benchmarks" ON)
option(TACTUS_BUILD_PYTHON "Build the Python package tactus (python/, needs .venv from scripts/setup.sh)" ON)
# libFuzzer targets of the file loaders (tests/fuzz, scripts/fuzz.sh): clang only; every library is
# built with coverage instrumentation. Without it, tests/fuzz still builds replay programs that run
# each target over its seed corpus as an ordinary test (label `fuzz`).
option(TACTUS_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(TACTUS_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TACTUS_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---------------------------------------------------------------- dependencies (Debian 12 packages)
# Not in sanitizer or fuzz builds: clang refuses a precompiled header built at another -O level
# (TACTUS_SANITIZE_O0_REGEX), and there code generation, not parsing, is the cost (docs/hardening.md).
set(TACTUS_USE_PCH ${TACTUS_PCH})
set(TACTUS_USE_UNITY ${TACTUS_UNITY})
if(NOT TACTUS_SANITIZE STREQUAL "" OR TACTUS_BUILD_FUZZ)
  set(TACTUS_USE_PCH OFF)
  set(TACTUS_USE_UNITY OFF)
endif()
if(TACTUS_USE_UNITY)
  # Every target defined below compiles its sources in batches (docs/hardening.md, "Build and
  # suite time"); a file that cannot share a batch gets SKIP_UNITY_BUILD_INCLUSION.
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${TACTUS_UNITY_BATCH})
  # Files with a file-local name that another file of their target defines too (compiled alone).
  set_source_files_properties(
    engine/tasks/localization_reproduction.cpp  # kCmPerM
    headless/cmd_reps.cpp                       # list_json
    app/sim_session.cpp                         # steady_seconds
    tests/algorithms/localization/voting_test.cpp   # stub_tool (reachable_angles_test.cpp)
    tests/algorithms/tactile/realtime_allocation_test.cpp  # replaces the global operator new/delete
    tests/engine/crash_safety/recording_end_test.cpp   # fresh_dir (atomic_save_test.cpp)
    tests/engine/crash_safety/recording_kill_test.cpp  # fresh_dir
    tests/engine/robot/robot_model_test.cpp     # kRobots, kPi (parallel_gripper_test.cpp, arm_sim_test.cpp)
    tests/engine/tactile_csv/tactile_csv_test.cpp   # message_of (tactile_csv_shear_test.cpp)
    tests/headless/scraping/scraping_cli_test.cpp   # scratch, run (learn_determinism_test.cpp)
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # A batch is one main file, so GCC takes a type of one file's anonymous namespace used in a
    # class of another as a header's and warns.
    add_compile_options(-Wno-subobject-linkage)
  endif()
endif()
# mold links the ~60 programs of the release build in a fraction of GNU ld's time. Not in sanitizer
# or fuzz builds (their links are a small part of those builds, and they stay as CI knows them).
option(TACTUS_MOLD "Link with mold (Debian's mold package) when it is installed" ON)
if(TACTUS_MOLD AND TACTUS_SANITIZE STREQUAL "" AND NOT TACTUS_BUILD_FUZZ)
  find_program(TACTUS_MOLD_PROGRAM ld.mold)
  if(TACTUS_MOLD_PROGRAM)
    include(CheckLinkerFlag)
    check_linker_flag(CXX -fuse-ld=mold TACTUS_LINKER_MOLD_WORKS)
    if(TACTUS_LINKER_MOLD_WORKS)
      add_link_options(-fuse-ld=mold)
    endif()
  endif()
endif()
find_package(PkgConfig REQUIRED)
# Double precision Bullet: millimetre foam penetrations and 1 kHz steps over long runs keep more
# significant digits; see README "Physics".
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(Threads REQUIRED)

# OpenCV through its three small -dev packages (core, imgproc, imgcodecs) instead of the
# libopencv-dev meta package, which pulls in every contrib module.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(mod core imgproc imgcodecs)
  find_library(OPENCV_${mod}_LIBRARY opencv_${mod} REQUIRED)
endforeach()
add_library(tactus_opencv INTERFACE)
target_include_directories(tactus_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(tactus_opencv INTERFACE ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY}
                                              ${OPENCV_imgcodecs_LIBRARY})

if(TACTUS_BUILD_APP)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # libimgui.a holds the GLFW and OpenGL3 backends; their headers sit in imgui/backends.
  set_property(TARGET PkgConfig::IMGUI APPEND PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${IMGUI_INCLUDEDIR}/backends)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
endif()

# ---------------------------------------------------------------- common settings
add_library(tactus_warnings INTERFACE)
target_compile_options(tactus_warnings INTERFACE -Wall -Wextra -Wpedantic)

set(TACTUS_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")

# Sources are collected per layer, so adding a file never means editing this list.
function(tactus_glob out)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${ARGN})
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# ---------------------------------------------------------------- algorithms/ (pure computation)
tactus_glob(ALGORITHMS_SOURCES algorithms/*.cpp)
add_library(tactus_algorithms STATIC ${ALGORITHMS_SOURCES})
target_include_directories(tactus_algorithms PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tactus_algorithms PUBLIC Eigen3::Eigen tactus_opencv PRIVATE tactus_warnings)
tactus_pch(tactus_algorithms ${TACTUS_PCH_STD} Eigen/Core Eigen/Geometry)

# ---------------------------------------------------------------- engine/ (Bullet world, sensors, tasks, io)
tactus_glob(ENGINE_SOURCES engine/*.cpp)
list(FILTER ENGINE_SOURCES EXCLUDE REGEX "/engine/render/")
add_library(tactus_engine STATIC ${ENGINE_SOURCES})
target_link_libraries(tactus_engine
  PUBLIC tactus_algorithms PkgConfig::BULLET nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::TOMLPP tactus_warnings)
tactus_pch(tactus_engine ${TACTUS_PCH_ENGINE})
# Objects from meshes (docs/objects.md): Assimp reads OBJ and STL, Bullet's HACD decomposes them.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_library(HACD_LIBRARY NAMES HACD-float64 REQUIRED)
target_link_libraries(tactus_engine PRIVATE PkgConfig::ASSIMP ${HACD_LIBRARY})
# URDF robots (engine/robot/urdf_loader.cpp) through Debian's liburdfdom-dev.
# Libraries only: its headers sit in /usr/include, and the .pc's "-I.../../../include" spelling of
# that path would put the system folder on the -I list, ahead of libstdc++'s own headers.
pkg_check_modules(URDFDOM REQUIRED urdfdom)
# TinyXML (urdfdom's own XML parser, in its public header) checks the joints form a tree first.
pkg_check_modules(TINYXML REQUIRED tinyxml)
target_link_libraries(tactus_engine PRIVATE ${URDFDOM_LINK_LIBRARIES} ${TINYXML_LINK_LIBRARIES})
# The checkout's absolute path reaches one file only, so two checkouts share ccache's objects.
set_source_files_properties(${CMAKE_SOURCE_DIR}/engine/scene/assets.cpp PROPERTIES
  COMPILE_DEFINITIONS TACTUS_DEFAULT_ASSETS_DIR="${TACTUS_ASSETS_DIR}")

# ---------------------------------------------------------------- engine/render (the only OpenGL code)
if(TACTUS_BUILD_APP)
  tactus_glob(RENDER_SOURCES engine/render/*.cpp)
  add_library(tactus_render STATIC ${RENDER_SOURCES})
  target_link_libraries(tactus_render PUBLIC tactus_engine PkgConfig::OPENGL PkgConfig::EGL
                                      PRIVATE tactus_warnings)
endif()

# ---------------------------------------------------------------- headless/ (tactus-headless CLI)
tactus_glob(HEADLESS_SOURCES headless/*.cpp)
list(FILTER HEADLESS_SOURCES EXCLUDE REGEX "/headless/main\\.cpp$")
add_library(tactus_cli STATIC ${HEADLESS_SOURCES})
target_link_libraries(tactus_cli PUBLIC tactus_engine PRIVATE tactus_warnings)
tactus_pch(tactus_cli ${TACTUS_PCH_ENGINE})
if(TACTUS_BUILD_APP)
  target_link_libraries(tactus_cli PUBLIC tactus_render)
  target_compile_definitions(tactus_cli PUBLIC TACTUS_HAVE_RENDER=1)
endif()
add_executable(tactus-headless headless/main.cpp)
target_link_libraries(tactus-headless PRIVATE tactus_cli tactus_warnings)

# ---------------------------------------------------------------- app/ (desktop studio)
if(TACTUS_BUILD_APP)
  tactus_glob(APP_SOURCES app/*.cpp)
  list(FILTER APP_SOURCES EXCLUDE REGEX "/app/main\\.cpp$")
  if(APP_SOURCES)
    add_library(tactus_app STATIC ${APP_SOURCES})
    target_link_libraries(tactus_app PUBLIC tactus_render tactus_cli PkgConfig::IMGUI PkgConfig::GLFW
                                     PRIVATE tactus_warnings)
    tactus_pch(tactus_app ${TACTUS_PCH_ENGINE} imgui.h)
  else()
    add_library(tactus_app INTERFACE)
    target_link_libraries(tactus_app INTERFACE tactus_render tactus_cli PkgConfig::IMGUI PkgConfig::GLFW)
  endif()
  add_executable(tactus app/main.cpp)
  target_link_libraries(tactus PRIVATE tactus_app tactus_warnings)
endif()

# ---------------------------------------------------------------- tests
if(TACTUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test program per folder under tests/<layer>/ (tests/algorithms/dmp -> tactus_tests_algorithms_dmp),
  # plus one for the files directly in tests/<layer>/, so work on one topic never breaks another's build.
  # One precompiled header for every test program (GoogleTest, Eigen, json), built once by a host
  # program that links only third-party targets, so no test waits for another's libraries. Not
  # Bullet: GCC refuses a header built with -DBT_USE_DOUBLE_PRECISION in the programs without it.
  if(TACTUS_USE_PCH)
    add_executable(tactus_test_pch ${CMAKE_SOURCE_DIR}/tests/pch_host.cpp)
    target_link_libraries(tactus_test_pch PRIVATE GTest::gtest GTest::gtest_main Eigen3::Eigen
                          nlohmann_json::nlohmann_json tactus_warnings)
    tactus_pch(tactus_test_pch ${TACTUS_PCH_STD} Eigen/Core Eigen/Geometry nlohmann/json.hpp gtest/gtest.h)
  endif()
  function(tactus_test_program name srcs)
    add_executable(${name} ${srcs})
    if(TACTUS_USE_PCH)
      target_precompile_headers(${name} REUSE_FROM tactus_test_pch)
    endif()
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock tactus_warnings)
    target_compile_definitions(${name} PRIVATE
      TACTUS_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
      TACTUS_HEADLESS_BIN="$<TARGET_FILE:tactus-headless>")
    # Tests may run the CLI. Not in TSan builds: only the `threaded` programs are built there and
    # none of them runs it, so the CLI layer is not compiled a third time in CI.
    if(NOT TACTUS_SANITIZE STREQUAL "thread")
      add_dependencies(${name} tactus-headless)
    endif()
    # Extra ctest labels from a line "// tactus-test-labels: threaded slow" in any source: `threaded`
    # programs also run under ThreadSanitizer (scripts/ci-sanitize.sh), `slow` ones are left out of
    # the AddressSanitizer run (docs/hardening.md).
    set(labels ${name})
    foreach(src ${srcs})
      file(STRINGS ${src} marks REGEX "^// tactus-test-labels:")
      foreach(m ${marks})
        string(REGEX REPLACE "^// tactus-test-labels:[ ]*" "" m "${m}")
        string(REGEX REPLACE "[ ,]+" ";" m "${m}")
        list(APPEND labels ${m})
      endforeach()
    endforeach()
    if(TACTUS_SANITIZE STREQUAL "address" AND name IN_LIST TACTUS_ASAN_SKIP)
      list(APPEND labels no-asan)
    endif()
    list(REMOVE_DUPLICATES labels)
    set_property(GLOBAL APPEND PROPERTY TACTUS_TESTS_ALL ${name})
    foreach(l ${labels})
      if(NOT l STREQUAL name)
        set_property(GLOBAL APPEND PROPERTY TACTUS_TESTS_LABELLED_${l} ${name})
      endif()
    endforeach()
    if("one-process" IN_LIST labels)
      # All of the program's tests in one process: their suite fixture (demonstrations and a skill,
      # 15 to 45 s) is built once instead of once per test (docs/hardening.md, "Build and suite time").
      set(filter "")
      if(TACTUS_GTEST_EXCLUDE)
        set(filter "--gtest_filter=-${TACTUS_GTEST_EXCLUDE}")
      endif()
      add_test(NAME ${name} COMMAND ${name} ${filter})
      set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 1800 COST 200)
      return()
    endif()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
    # The labels are set by a script ctest reads after the discovered tests (a list given through
    # gtest_discover_tests' PROPERTIES loses all but its first element on the way).
    set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    # COST: a clean checkout has no timings of earlier runs, and ctest would start the slowest
    # tests (numbered late) last, leaving one core idle at the end; `slow` ones start first.
    set(cost 1)
    if("slow" IN_LIST labels)
      set(cost 100)
    endif()
    file(WRITE ${label_script} "if(DEFINED ${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\" COST ${cost})\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
  endfunction()
  function(tactus_test_suite name dir)
    file(GLOB top CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(top)
      tactus_test_program(${name} "${top}" ${ARGN})
    endif()
    file(GLOB subdirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${dir}/*)
    foreach(sub ${subdirs})
      if(IS_DIRECTORY ${sub})
        file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${sub}/*.cpp)
        if(srcs)
          get_filename_component(topic ${sub} NAME)
          string(REPLACE "-" "_" topic ${topic})
          tactus_test_program(${name}_${topic} "${srcs}" ${ARGN})
        endif()
      endif()
    endforeach()
  endfunction()
  tactus_test_suite(tactus_tests_algorithms tests/algorithms tactus_algorithms)
  tactus_test_suite(tactus_tests_engine tests/engine tactus_engine)
  tactus_test_suite(tactus_tests_cli tests/headless tactus_cli)
  if(TACTUS_BUILD_APP)
    tactus_test_suite(tactus_tests_render tests/render tactus_render)
    tactus_test_suite(tactus_tests_app tests/app tactus_app)
    # App tests may start the real app binary.
    get_property(app_tests DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${app_tests})
      if(t MATCHES "^tactus_tests_app")
        add_dependencies(${t} tactus)
        target_compile_definitions(${t} PRIVATE TACTUS_APP_BIN="$<TARGET_FILE:tactus>")
      endif()
    endforeach()
  endif()
  # The threaded parts of learning for the TSan stage (label `threaded`): learn_feedback on a pool of
  # threads and the studio's background learning, built from app/learning_controller.cpp alone (no
  # GUI code), so every build has it, with or without the app.
  tactus_test_program(tactus_tests_threaded_learning
    "${CMAKE_SOURCE_DIR}/tests/threaded/learning_threads_test.cpp;${CMAKE_SOURCE_DIR}/app/learning_controller.cpp"
    tactus_engine)
  # Build targets of the sanitizer stages (scripts/ci-sanitize.sh, docs/hardening.md):
  # - tactus_tests_threaded: the programs labelled `threaded` (the TSan stage);
  # - tactus_tests_sanitize: every program except those labelled `long` or `no-asan` (the ASan
  #   stage; the corpus replays of tests/fuzz join it there).
  get_property(threaded GLOBAL PROPERTY TACTUS_TESTS_LABELLED_threaded)
  add_custom_target(tactus_tests_threaded)
  if(threaded)
    add_dependencies(tactus_tests_threaded ${threaded})
  endif()
  get_property(all_tests GLOBAL PROPERTY TACTUS_TESTS_ALL)
  get_property(long_tests GLOBAL PROPERTY TACTUS_TESTS_LABELLED_long)
  get_property(no_asan_tests GLOBAL PROPERTY TACTUS_TESTS_LABELLED_no-asan)
  if(long_tests OR no_asan_tests)
    list(REMOVE_ITEM all_tests ${long_tests} ${no_asan_tests})
  endif()
  add_custom_target(tactus_tests_sanitize)
  if(all_tests)
    add_dependencies(tactus_tests_sanitize ${all_tests})
  endif()
endif()
if(TACTUS_BUILD_TESTS OR TACTUS_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)  # fuzz targets of the loaders (replayed over their corpus as tests)
endif()
if(NOT TACTUS_SANITIZE STREQUAL "" AND NOT TACTUS_BUILD_FUZZ AND TACTUS_SANITIZE_O0_REGEX)
  get_property(root_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  set(fuzz_dir_targets "")
  if(TACTUS_BUILD_TESTS)
    get_property(fuzz_dir_targets DIRECTORY tests/fuzz PROPERTY BUILDSYSTEM_TARGETS)
  endif()
  foreach(t ${root_targets} ${fuzz_dir_targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE" AND t MATCHES "${TACTUS_SANITIZE_O0_REGEX}")
      set_property(TARGET ${t} APPEND PROPERTY COMPILE_OPTIONS -O0)
    endif()
  endforeach()
endif()

# ---------------------------------------------------------------- python/ (import tactus)
# Not in sanitizer or fuzz builds: an instrumented extension needs its runtime preloaded into Python.
if(TACTUS_BUILD_PYTHON AND TACTUS_SANITIZE STREQUAL "" AND NOT TACTUS_BUILD_FUZZ)
  add_subdirectory(python)
endif()

# ---------------------------------------------------------------- benchmarks
if(TACTUS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  tactus_glob(BENCH_SOURCES bench/*.cpp)
  if(BENCH_SOURCES)
    add_executable(tactus-bench ${BENCH_SOURCES})
    target_link_libraries(tactus-bench PRIVATE tactus_cli benchmark::benchmark benchmark::benchmark_main
                                       tactus_warnings)
  endif()
endif()
