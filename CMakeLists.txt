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
option(LANEVM_CORE_ONLY "Build the core library alone (the VM and the API for .lvm files, no compiler, glslang or \
SPIRV-Tools), with lanevm-run-lvm and the VM's own tests, as a device that runs programs compiled ahead of time \
links (make test-arm64)" OFF)
option(LANEVM_FUZZ "Build the libFuzzer targets (needs clang; make fuzz)" OFF)
set(LANEVM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

add_compile_options(-Wall -Wextra)
# GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
# One statement a line: clang (the sanitizer and fuzzer build) warns where
# the comma operator joins statements.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-Wcomma)
endif()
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

if(LANEVM_FUZZ)
  # Coverage for libFuzzer in every library; the drivers add the fuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
if(LANEVM_CORE_ONLY)
  include(cmake/CoreOnly.cmake)
  add_subdirectory(vm)
  add_subdirectory(compiler)
  add_subdirectory(runtime)
  add_subdirectory(tools)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
  return()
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
add_subdirectory(fuzz)
include(cmake/Install.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# The first user of the API, built as any other embedder would build it.
add_subdirectory(samples/rasterizer)
