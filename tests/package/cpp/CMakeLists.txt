# A consumer of the installed package, in C++, through find_package.
cmake_minimum_required(VERSION 3.25)
project(lanevm_consumer CXX)
find_package(lanevm 0.1 CONFIG REQUIRED)
add_executable(cpp_consumer consumer.cpp)
target_link_libraries(cpp_consumer PRIVATE lanevm::lanevm)
# The README's API example, extracted by PackageTest.cmake.
add_executable(readme_example ${README_EXAMPLE})
target_link_libraries(readme_example PRIVATE lanevm::lanevm)
