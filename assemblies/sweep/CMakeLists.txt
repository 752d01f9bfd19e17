# Shear-rate sweeps of the rolling models and the model-comparison report (built on the solver).
add_library(rollbench_sweep STATIC
  src/io.cpp src/analysis.cpp src/plan.cpp src/runner.cpp src/report.cpp src/solver_backend.cpp src/shard.cpp)
target_include_directories(rollbench_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rollbench_sweep PUBLIC rollbench_assemblies rollbench::laws nlohmann_json::nlohmann_json
  PRIVATE rollbench_warnings)

# The solver backend is compiled in once the solver library has sources (until then the
# `sweep` command says the solver is not built; the sweep machinery and its tests still build).
get_target_property(_rb_asm_type rollbench_assemblies TYPE)
if(NOT _rb_asm_type STREQUAL "INTERFACE_LIBRARY"
   AND EXISTS ${PROJECT_SOURCE_DIR}/assemblies/include/rollbench/assemblies/assemblies.hpp)
  target_compile_definitions(rollbench_sweep PRIVATE ROLLBENCH_HAVE_SOLVER=1)
endif()

if(BUILD_TESTING)
  add_executable(sweep_tests tests/sweep_tests.cpp tests/shard_tests.cpp)
  target_link_libraries(sweep_tests PRIVATE rollbench_sweep rollbench_warnings GTest::gtest_main)
  add_test(NAME sweep_tests COMMAND sweep_tests)
  set_tests_properties(sweep_tests PROPERTIES LABELS assemblies)
  # the tiny sweep unsharded against 2 shards run by GNU parallel and merged (fails if parallel is missing)
  add_test(NAME sweep_shards
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/shard_test.sh $<TARGET_FILE:rollbench>
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_shards_work)
  set_tests_properties(sweep_shards PROPERTIES LABELS assemblies TIMEOUT 300)
endif()
