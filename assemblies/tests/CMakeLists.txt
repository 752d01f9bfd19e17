add_executable(assemblies_tests solver_tests.cpp)
target_link_libraries(assemblies_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
# The solver library's code generation (assemblies/CMakeLists.txt): the tests instantiate the
# engine, and WindowedVectorLoopEqualsPlainPairLoop must check its vectorised loop.
target_compile_options(assemblies_tests PRIVATE -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off
  -fno-tree-loop-distribute-patterns)
if(ROLLBENCH_NATIVE)
  target_compile_options(assemblies_tests PRIVATE -march=native)
  if(ROLLBENCH_HAS_VECTOR_WIDTH_FLAG)
    target_compile_options(assemblies_tests PRIVATE -mprefer-vector-width=512)
  endif()
endif()
add_test(NAME assemblies_solver COMMAND assemblies_tests --gtest_filter=-*Slow*)
set_tests_properties(assemblies_solver PROPERTIES LABELS assemblies TIMEOUT 600)
add_test(NAME assemblies_mu_slow COMMAND assemblies_tests --gtest_filter=*Slow*)
set_tests_properties(assemblies_mu_slow PROPERTIES LABELS "assemblies;slow" TIMEOUT 1200)
