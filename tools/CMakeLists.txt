add_executable(lanevm lanevm.cpp)
target_link_libraries(lanevm PRIVATE lanevm_compiler lanevm_vm CLI11::CLI11)
