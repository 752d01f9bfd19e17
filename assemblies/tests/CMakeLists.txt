add_executable(assemblies_tests solver_tests.cpp)
target_link_libraries(assemblies_tests PRIVATE rollbench_assemblies rollbench_warnings GTest::gtest_main)
# The solver library's code generation (assemblies/CMakeLists.txt): the tests instantiate the
# engine, and WindowedVectorLoopEqualsPlainPairLoop must check its vectorised loop.
rollbench_solver_codegen(assemblies_tests)
add_test(NAME assemblies_solver COMMAND assemblies_tests --gtest_filter=-*Slow*)
set_tests_properties(assemblies_solver PROPERTIES LABELS assemblies TIMEOUT 600)
add_test(NAME assemblies_mu_slow COMMAND assemblies_tests --gtest_filter=*Slow*)
set_tests_properties(assemblies_mu_slow PROPERTIES LABELS "assemblies;slow" TIMEOUT 1200)
