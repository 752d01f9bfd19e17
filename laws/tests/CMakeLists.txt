# Law library tests (ctest label `properties`): the typed property suite over every registered
# rolling and twisting law, the rolling-velocity table, normal and tangential laws, the registry;
# the install/export test (find_package(rollbench) from an install prefix); the `rollbench laws`
# command.
add_executable(law_property_tests property_tests.cpp kinematics_tests.cpp normal_tangential_tests.cpp)
target_link_libraries(law_property_tests PRIVATE rollbench::laws rollbench_warnings GTest::gtest_main Eigen3::Eigen)
# One ctest entry per gtest case, so that a failure names the law and the property.
include(GoogleTest)
gtest_discover_tests(law_property_tests PROPERTIES LABELS properties DISCOVERY_TIMEOUT 60)

# The laws-only configuration: configure this source tree afresh with ROLLBENCH_BUILD_TESTS,
# _BENCHMARKS and _APP OFF (and assert that no third-party package was looked for), install it
# into a fresh prefix, then configure, build and run a consumer project that only knows
# find_package(rollbench).
add_test(NAME law_install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(law_install_consumer PROPERTIES LABELS "properties;install" TIMEOUT 300)

# `rollbench laws`: exits 0 and lists at least 15 rolling + twisting laws; an unknown name exits
# non-zero and lists the valid names.
if(ROLLBENCH_BUILD_APP)
  add_test(NAME cli_laws_listing
    COMMAND ${CMAKE_COMMAND} -DROLLBENCH=$<TARGET_FILE:rollbench> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_laws.cmake)
  set_tests_properties(cli_laws_listing PROPERTIES LABELS properties TIMEOUT 60)

  # The README's law table is `rollbench laws --markdown` (generated from the headers). Not in
  # the sanitizer build: its fast-path column is that build's one loop (ROLLBENCH_MINIMAL_FAST_PATH),
  # not the README's; the main build checks the table.
  if(NOT ROLLBENCH_SANITIZE)
    add_test(NAME readme_law_table
      COMMAND ${CMAKE_COMMAND} -DROLLBENCH=$<TARGET_FILE:rollbench> -DREADME=${PROJECT_SOURCE_DIR}/README.md
        -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_law_table.cmake)
    set_tests_properties(readme_law_table PROPERTIES LABELS properties TIMEOUT 60)
  endif()
endif()

# The law fuzzer (fuzz_laws.cpp): every registered law combination on random contacts with
# random parameters in their allowed ranges, a fixed number of iterations here; run it longer
# on demand (`fuzz_laws --iterations N --seed S`).
add_executable(fuzz_laws fuzz_laws.cpp)
target_link_libraries(fuzz_laws PRIVATE rollbench::laws rollbench_warnings)
add_test(NAME fuzz_laws COMMAND fuzz_laws --iterations 200000 --seed 1)
set_tests_properties(fuzz_laws PROPERTIES LABELS "robustness;fuzz;properties" TIMEOUT 600)
