cmake_minimum_required(VERSION 3.25)
project(lanevm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LANEVM_WERROR "Treat warnings as errors" OFF)
set(LANEVM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

# -Wno-restrict: GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wno-restrict)
# Every backend must round a * b + c twice, as the scalar reference does:
# no silent fusing into FMA.
add_compile_options(-ffp-contract=off)
if(LANEVM_WERROR)
  add_compile_options(-Werror)
endif()
if(LANEVM_SANITIZE)
  # glslang is built without RTTI, so UBSan's vptr check (which needs the
  # typeinfo of glslang's AST classes) cannot link; every other check runs.
  add_compile_options(-fsanitize=${LANEVM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -fno-sanitize=vptr)
  add_link_options(-fsanitize=${LANEVM_SANITIZE})
endif()

# Debian's glslang 12 package needs Threads found before it configures.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(vm)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(conform)
add_subdirectory(tools)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
