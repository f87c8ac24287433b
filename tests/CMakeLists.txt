find_package(GTest REQUIRED)

add_executable(lanevm_tests
  test_appendix_a.cpp
  test_bad_input.cpp
  test_frontend.cpp
  test_limits.cpp
  test_packing.cpp
  test_reflection.cpp
)
target_link_libraries(lanevm_tests PRIVATE lanevm_compiler lanevm_vm GTest::gtest_main)
target_compile_definitions(lanevm_tests PRIVATE
  LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(lanevm_tests)
