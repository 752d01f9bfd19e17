add_executable(assemblies_tests solver_tests.cpp)
target_link_libraries(assemblies_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
# The solver library's code generation (assemblies/CMakeLists.txt): the tests instantiate the
# engine, and WindowedVectorLoopEqualsPlainPairLoop must check its vectorised loop.
rollbench_solver_codegen(assemblies_tests)
add_test(NAME assemblies_solver COMMAND assemblies_tests --gtest_filter=-*Slow*)
set_tests_properties(assemblies_solver PROPERTIES LABELS assemblies TIMEOUT 600)
if(ROLLBENCH_SANITIZE)
  # ~80 s in the Release build; the sanitizer build runs the laws off the fast path through the
  # per-contact switch, under AddressSanitizer: several times longer
  set_tests_properties(assemblies_solver PROPERTIES TIMEOUT 2400)
endif()
add_test(NAME assemblies_mu_slow COMMAND assemblies_tests --gtest_filter=*Slow*)
set_tests_properties(assemblies_mu_slow PROPERTIES LABELS "assemblies;slow" TIMEOUT 1200)

# Files read back cannot lie: a checkpoint and a sample file with a byte changed at many offsets,
# or cut short, are errors naming the file (ctest label robustness).
add_executable(assemblies_robustness_tests robustness_tests.cpp)
target_link_libraries(assemblies_robustness_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
add_test(NAME assemblies_robustness COMMAND assemblies_robustness_tests)
set_tests_properties(assemblies_robustness PROPERTIES LABELS "robustness;assemblies" TIMEOUT 600)

# The case-reader fuzzer (fuzz_case_reader.cpp): mutated case files and presets through the JSON readers,
# a fixed number of iterations here; longer on demand (`fuzz_case_reader --iterations N --seed S`).
add_executable(fuzz_case_reader fuzz_case_reader.cpp)
target_link_libraries(fuzz_case_reader PRIVATE rollbench_sweep rollbench_assemblies rollbench_warnings nlohmann_json::nlohmann_json)
add_test(NAME fuzz_case_reader COMMAND fuzz_case_reader --iterations 20000 --seed 1)
set_tests_properties(fuzz_case_reader PROPERTIES LABELS "robustness;fuzz;assemblies" TIMEOUT 600)

# The micro-structure measures on constructed contact sets with known answers (fabric.hpp).
add_executable(fabric_tests fabric_tests.cpp)
target_link_libraries(fabric_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(fabric_tests TEST_LIST fabric_test_names PROPERTIES TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# The biaxial-test measures and the shear-band finder on closed-form curves and constructed
# displacement fields (biaxial_analysis.hpp, docs/biaxial.md).
add_executable(biaxial_tests biaxial_tests.cpp)
target_link_libraries(biaxial_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
gtest_discover_tests(biaxial_tests TEST_LIST biaxial_test_names PROPERTIES TIMEOUT 300 DISCOVERY_TIMEOUT 60)
# gtest_discover_tests (CMake 3.25) splits a list-valued property ("assemblies;biaxial" becomes the
# label assemblies and a property named biaxial), so the two labels are set after discovery.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/biaxial_labels.cmake
  "set_tests_properties(\${biaxial_test_names} PROPERTIES LABELS \"assemblies;biaxial\")\n"
  "set_tests_properties(\${fabric_test_names} PROPERTIES LABELS \"assemblies;fabric\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/biaxial_labels.cmake)

# The biaxial test's solver side (biaxial_run_tests.cpp): box sample, consolidation, wall
# stresses against the Love–Weber average, the lateral servo, ledger, threads, bad input.
add_executable(biaxial_run_tests biaxial_run_tests.cpp)
target_link_libraries(biaxial_run_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
add_test(NAME assemblies_biaxial_run COMMAND biaxial_run_tests)
set_tests_properties(assemblies_biaxial_run PROPERTIES LABELS "assemblies;biaxial" TIMEOUT 600)
