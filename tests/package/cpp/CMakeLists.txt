# Consumers of the installed package through find_package: a C++ one of
# the full library, the README's API example, and the core consumer (C)
# against the core component alone.
cmake_minimum_required(VERSION 3.25)
project(lanevm_consumer C CXX)
find_package(lanevm 0.1 CONFIG REQUIRED COMPONENTS lanevm core)
add_executable(cpp_consumer consumer.cpp)
target_link_libraries(cpp_consumer PRIVATE lanevm::lanevm)
# The README's API example, extracted by PackageTest.cmake.
add_executable(readme_example ${README_EXAMPLE})
target_link_libraries(readme_example PRIVATE lanevm::lanevm)
add_executable(core_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../core/core_consumer.c)
target_link_libraries(core_consumer PRIVATE lanevm::core)
