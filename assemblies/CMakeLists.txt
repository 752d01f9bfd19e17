# The assembly solver (rollbench_assemblies): sample preparation, one sheared case, LAMMPS data
# files, snapshots, checkpoints. The sweep and report layer lives in assemblies/sweep.
add_library(rollbench_assemblies STATIC
  src/api.cpp src/json_config.cpp src/sample.cpp src/prep.cpp src/run_case.cpp src/run_case_2d.cpp src/run_case_3d.cpp
  src/run_case_2d_fast.cpp src/run_case_3d_fast.cpp src/fabric.cpp
  src/biaxial.cpp src/biaxial_fast.cpp src/biaxial_other.cpp src/biaxial_analysis.cpp)
target_include_directories(rollbench_assemblies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rollbench_assemblies PUBLIC rollbench::laws OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRIVATE rollbench_warnings)
# Speed: the step loop is compiled per model; -fno-math-errno lets loop-invariant libm calls
# (e.g. a law's log e) be hoisted and sqrt be one instruction; -ffp-contract=off keeps results
# independent of FMA contraction, so the 1- and 2-thread paths (and the vector and scalar forms
# of the contact loop) stay bit-identical; -fno-trapping-math lets the compiler evaluate both
# sides of a law's select (no FP exception is ever enabled here), so the contact loop vectorises;
# 512-bit vectors where the CPU has them (measured 4.7x on the contact evaluation, 8 lanes);
# -fno-tree-loop-distribute-patterns: a law output that is constant zero (e.g. no twisting)
# would otherwise be split off the contact loop as a memset, which stops its vectorisation.
option(ROLLBENCH_NATIVE "compile the assembly solver for this machine's CPU (-march=native)" ON)
if(ROLLBENCH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mprefer-vector-width=512 ROLLBENCH_HAS_VECTOR_WIDTH_FLAG)
endif()
# The solver's code generation, for every target that compiles its contact loop (the library,
# its tests, the benchmarks).
function(rollbench_solver_codegen target)
  target_compile_options(${target} PRIVATE -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off
    -fno-tree-loop-distribute-patterns)
  if(ROLLBENCH_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
    if(ROLLBENCH_HAS_VECTOR_WIDTH_FLAG)
      target_compile_options(${target} PRIVATE -mprefer-vector-width=512)
    endif()
  endif()
endfunction()
rollbench_solver_codegen(rollbench_assemblies)

if(ROLLBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
