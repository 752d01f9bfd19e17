cmake_minimum_required(VERSION 3.25)
project(rollbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# What to build. The law library (rollbench::laws, header-only, with rollbench::util) is always
# configured and installed; it needs no third-party package. With all three options OFF nothing
# else is configured and no other package is looked for (the install test, law_install_consumer,
# checks exactly that configuration).
option(ROLLBENCH_BUILD_TESTS "the test suites (GoogleTest, Eigen), registered with ctest" ON)
option(ROLLBENCH_BUILD_BENCHMARKS "the Google Benchmark suites and the race against LAMMPS/LIGGGHTS" ON)
option(ROLLBENCH_BUILD_APP "the rollbench command line" ON)
if(ROLLBENCH_BUILD_APP AND NOT ROLLBENCH_BUILD_BENCHMARKS)
  message(FATAL_ERROR "ROLLBENCH_BUILD_APP=ON needs ROLLBENCH_BUILD_BENCHMARKS=ON (the `rollbench bench` command runs "
                      "the benchmark suites); set both ON, or ROLLBENCH_BUILD_APP=OFF")
endif()

# The sanitizer build (.ci/run builds and runs it after the README's test command):
# AddressSanitizer and UndefinedBehaviorSanitizer on every target, every finding fatal. The solver
# is compiled with ROLLBENCH_MINIMAL_FAST_PATH (registry.hpp: one vectorised loop instead of 32,
# every other law through the per-contact switch, the same numbers), without which its two
# step-loop files take ~25 min each to compile sanitized; the one-place test (a copy of every
# consumer) is left out of it. Use with ROLLBENCH_NATIVE=OFF to check the portable build too.
option(ROLLBENCH_SANITIZE "build with -fsanitize=address,undefined (and ROLLBENCH_MINIMAL_FAST_PATH)" OFF)
if(ROLLBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(ROLLBENCH_MINIMAL_FAST_PATH)
endif()

# Warnings for the project's own code.
add_library(rollbench_warnings INTERFACE)
target_compile_options(rollbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

if(ROLLBENCH_BUILD_TESTS)
  include(CTest)
  find_package(GTest REQUIRED)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # the law property tests' reference rotations
endif()

add_subdirectory(util)
add_subdirectory(laws)

# The drivers, the battery, the solver and the sweep: what the tests, the benchmarks and the
# command line are built on.
if(ROLLBENCH_BUILD_TESTS OR ROLLBENCH_BUILD_BENCHMARKS OR ROLLBENCH_BUILD_APP)
  find_package(Boost 1.74 REQUIRED)  # Odeint is header-only
  find_package(GSL REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  add_subdirectory(singlecontact)
  add_subdirectory(verification)
  add_subdirectory(assemblies)
  add_subdirectory(assemblies/sweep)
endif()
if(ROLLBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  find_package(CLI11 REQUIRED)  # the race's rollbench side
  add_subdirectory(benchmarks)
endif()
if(ROLLBENCH_BUILD_APP)
  find_package(CLI11 REQUIRED)
  add_subdirectory(app)
endif()
if(ROLLBENCH_BUILD_TESTS)
  add_subdirectory(docs)
endif()
# The one-place test: a test-only law through every consumer (tests/one_place/CMakeLists.txt).
if(ROLLBENCH_BUILD_TESTS AND ROLLBENCH_BUILD_APP AND NOT ROLLBENCH_SANITIZE)
  add_subdirectory(tests/one_place)
endif()
