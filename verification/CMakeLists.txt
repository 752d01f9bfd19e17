# The verification battery (protocols, figures, verdicts, outputs) and its ctest assertions
# (label `verification`).
add_library(rollbench_verification STATIC src/law_table.cpp src/protocols_pair.cpp src/protocols_cycle.cpp
  src/protocols_ball.cpp src/protocols_ss.cpp src/battery.cpp src/user_case.cpp src/engines_run.cpp
  src/engines_protocols.cpp src/engines_output.cpp)
target_include_directories(rollbench_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rollbench_verification PUBLIC rollbench_singlecontact PRIVATE nlohmann_json::nlohmann_json
  rollbench_warnings)

if(ROLLBENCH_BUILD_TESTS)
  add_executable(verification_tests tests/verification_tests.cpp tests/sphere_sphere_tests.cpp tests/user_case_tests.cpp)
  target_include_directories(verification_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(verification_tests PRIVATE rollbench_verification rollbench_warnings GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(verification_tests PROPERTIES LABELS verification TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()
