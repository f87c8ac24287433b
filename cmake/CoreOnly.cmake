# What a core-only build (LANEVM_CORE_ONLY) needs besides the VM: nlohmann-json
# for the core, and GoogleTest for the VM's tests. A cross build
# (cmake/aarch64-linux-gnu.cmake) finds neither for the target: both come
# from the host's Debian packages, nlohmann-json as the headers it is and
# GoogleTest built from the sources that libgtest-dev ships.
find_package(Threads REQUIRED)
set(LANEVM_JSON_INCLUDE_DIR "/usr/include" CACHE PATH "Where nlohmann/json.hpp is, for cross builds")
set(LANEVM_GOOGLETEST_SOURCE "/usr/src/googletest" CACHE PATH "GoogleTest's sources, for cross builds")
if(CMAKE_CROSSCOMPILING)
  # Only nlohmann/ from the host's include directory, never the rest of it.
  set(headers ${CMAKE_BINARY_DIR}/host-headers)
  file(MAKE_DIRECTORY ${headers})
  file(CREATE_LINK ${LANEVM_JSON_INCLUDE_DIR}/nlohmann ${headers}/nlohmann SYMBOLIC)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  target_include_directories(nlohmann_json::nlohmann_json INTERFACE ${headers})
  if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
    add_subdirectory(${LANEVM_GOOGLETEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
    if(NOT TARGET GTest::gtest_main)  # GoogleTest 1.11 and older name it gtest_main only
      add_library(GTest::gtest_main ALIAS gtest_main)
    endif()
  endif()
else()
  find_package(nlohmann_json CONFIG REQUIRED)
  find_package(GTest REQUIRED)
endif()
