include(GoogleTest)
# One surface cache for every test of a ctest run: the sample DEMs are analysed once, not by
# every test process (under ASan that analysis was most of the suite's time). It is emptied
# when a ctest run starts (the fixture below), so a change to the analysis is always tested.
set(TSUN_TEST_CACHE_DIR ${CMAKE_BINARY_DIR}/test-cache)
add_test(NAME test_cache_emptied COMMAND ${CMAKE_COMMAND} -E rm -rf ${TSUN_TEST_CACHE_DIR})
set_tests_properties(test_cache_emptied PROPERTIES FIXTURES_SETUP test_cache)
file(GLOB _unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(tsun_unit_tests ${_unit_tests})
target_compile_definitions(tsun_unit_tests PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TSUN_TEST_CACHE_DIR="${TSUN_TEST_CACHE_DIR}")
target_include_directories(tsun_unit_tests PRIVATE support)
target_link_libraries(tsun_unit_tests PRIVATE tsun_styles tsun_core GTest::gtest GTest::gtest_main)
tsun_link_image_code(tsun_unit_tests)
tsun_precompile(tsun_unit_tests <gtest/gtest.h> <OpenImageIO/imageio.h>)
# With the precompiled header GCC 12 inlines differently and reports a std::string copy of
# "more than PTRDIFF_MAX bytes" in two tests (its known -Wstringop-overflow false positive).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(unit/diffusion_test.cpp e2e/styles_test.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-stringop-overflow)
endif()
gtest_discover_tests(tsun_unit_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
  PROPERTIES FIXTURES_REQUIRED test_cache)

# End to end: the tsun command on the sample and on bad input.
add_executable(tsun_e2e_tests e2e/render_test.cpp e2e/bad_input_test.cpp e2e/stroke_test.cpp
  e2e/styles_test.cpp e2e/paint2d_test.cpp e2e/dcc_test.cpp e2e/look_test.cpp
  e2e/corpus_test.cpp e2e/faults_test.cpp e2e/styles_apart_test.cpp e2e/cryptomatte_test.cpp
  e2e/proxy_test.cpp)
target_compile_definitions(tsun_e2e_tests PRIVATE
  TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TSUN_BINARY="$<TARGET_FILE:tsun>"
  TSUN_TEST_CACHE_DIR="${TSUN_TEST_CACHE_DIR}")
target_include_directories(tsun_e2e_tests PRIVATE support)
target_link_libraries(tsun_e2e_tests PRIVATE tsun_core GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json)
tsun_link_image_code(tsun_e2e_tests)
tsun_precompile(tsun_e2e_tests <gtest/gtest.h> <OpenImageIO/imageio.h>)
add_dependencies(tsun_e2e_tests tsun)
# Seconds an end-to-end test may take (the sanitize preset allows more: ASan is slower).
set(TSUN_E2E_TIMEOUT 600 CACHE STRING "Seconds an end-to-end test may take")
gtest_discover_tests(tsun_e2e_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
  PROPERTIES TIMEOUT ${TSUN_E2E_TIMEOUT} FIXTURES_REQUIRED test_cache)
# (NO_PRETTY_VALUES: a name with " # GetParam() = ..." in it has spaces, which ctest's record of
# each test's time cannot hold, so those tests were always started last.)

# How long the longest tests take (seconds, release; test_costs.cmake): ctest starts the longest
# first even on a fresh clone, which has no record of its own yet, so the run does not end on
# one long test while the other core idles.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)

# The shipped OCIO config must pass OpenColorIO's own checker (its exit status and its report).
add_test(NAME ocio_config_passes_ociocheck
         COMMAND ${CMAKE_SOURCE_DIR}/tests/colour/ociocheck_test.sh
                 ${CMAKE_SOURCE_DIR}/config/ocio/config.ocio)

# Broken plugins for the bad-input tests, each in a folder of its own.
foreach(_bad bad_abi no_entry dup_style)
  add_library(test_plugin_${_bad} MODULE plugins/${_bad}.cpp)
  set_target_properties(test_plugin_${_bad} PROPERTIES PREFIX "" OUTPUT_NAME ${_bad}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/${_bad})
  target_include_directories(test_plugin_${_bad} PRIVATE
    $<TARGET_PROPERTY:tsun_core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(test_plugin_${_bad} PRIVATE Imath::Imath)
  add_dependencies(tsun_e2e_tests test_plugin_${_bad})
endforeach()
add_dependencies(tsun_e2e_tests ox_hair)
target_compile_definitions(tsun_e2e_tests PRIVATE TSUN_BUILD_DIR="${CMAKE_BINARY_DIR}")

# The farm: a real one-node Slurm (munged, slurmctld, slurmd started and stopped by the test).
add_test(NAME farm_slurm_shot COMMAND ${CMAKE_SOURCE_DIR}/tests/farm/slurm_test.sh
         $<TARGET_FILE:tsun> ${CMAKE_SOURCE_DIR} ${TSUN_TEST_CACHE_DIR})
set_tests_properties(farm_slurm_shot PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED test_cache COST 190)  # seconds under the sanitizers
add_test(NAME farm_task_puts_malloc_on_huge_pages
         COMMAND ${CMAKE_SOURCE_DIR}/tests/farm/task_env_test.sh ${CMAKE_SOURCE_DIR})
add_test(NAME farm_submit_plans_and_refuses COMMAND ${CMAKE_SOURCE_DIR}/tests/farm/submit_args_test.sh
         $<TARGET_FILE:tsun> ${CMAKE_SOURCE_DIR})

if(TSUN_FUZZ)
  add_subdirectory(fuzz)
endif()
