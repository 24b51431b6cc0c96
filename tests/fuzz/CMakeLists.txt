# Fuzz targets of the loaders of external input: one file per target in targets/NAME.cpp (it
# defines LLVMFuzzerTestOneInput), its seed corpus in corpus/NAME/, an optional dictionary in
# dict/NAME.dict. Adding a target is adding that one file (and, better, a few seed files).
#
# - TACTUS_BUILD_FUZZ=ON (clang, scripts/fuzz.sh): fuzz_NAME is a libFuzzer program.
# - otherwise: fuzz_NAME runs the target once over every file of corpus/NAME (replay_main.cpp) and
#   is registered as the ctest `fuzz_replay.NAME` (labels `fuzz`, `fuzz_NAME`), so the corpus --
#   including every input that once crashed a loader -- is a regression test in every build,
#   also under the sanitizers.
file(GLOB fuzz_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)
add_custom_target(tactus_fuzz_targets)
foreach(src ${fuzz_targets})
  get_filename_component(name ${src} NAME_WE)
  set(exe fuzz_${name})
  if(TACTUS_BUILD_FUZZ)
    add_executable(${exe} ${src})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE tactus_engine tactus_warnings)
  add_dependencies(tactus_fuzz_targets ${exe})
  if(TARGET tactus_tests_sanitize AND NOT TACTUS_BUILD_FUZZ)
    add_dependencies(tactus_tests_sanitize ${exe})
  endif()
  if(NOT TACTUS_BUILD_FUZZ AND TACTUS_BUILD_TESTS)
    add_test(NAME fuzz_replay.${name}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS "fuzz;${exe}" TIMEOUT 600)
  endif()
endforeach()
