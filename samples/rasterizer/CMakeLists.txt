# The software rasterizer sample. It sees lanevm only through the installed
# API (<lanevm/...> and lanevm::lanevm): inside lanevm's build it takes the
# library target, anywhere else find_package(lanevm) finds an install:
#   cmake -S samples/rasterizer -B build-raster -DCMAKE_PREFIX_PATH=/usr/local
cmake_minimum_required(VERSION 3.20)
project(lanevm_rasterizer LANGUAGES CXX)

if(NOT TARGET lanevm::lanevm)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(lanevm CONFIG REQUIRED)
endif()
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(lanevm_raster STATIC
  src/Assembly.cpp
  src/Clipping.cpp
  src/Framebuffer.cpp
  src/FragmentOps.cpp
  src/FragmentStage.cpp
  src/Rasterize.cpp
  src/Renderer.cpp
  src/Setup.cpp
  src/VertexStage.cpp
)
target_include_directories(lanevm_raster PUBLIC src)
target_link_libraries(lanevm_raster PUBLIC lanevm::lanevm PNG::PNG Threads::Threads)

add_library(lanevm_demo_scene STATIC demo/Scene.cpp demo/LanevmRender.cpp demo/Compare.cpp)
target_include_directories(lanevm_demo_scene PUBLIC demo)
target_link_libraries(lanevm_demo_scene PUBLIC lanevm_raster glm::glm)

# Mesa's picture of the scene, where EGL and GLES are installed (Debian:
# libegl-dev libgles-dev libgl1-mesa-dri); without them the comparison
# reports itself skipped.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(DEMO_MESA IMPORTED_TARGET egl glesv2)
endif()
add_executable(lanevm-demo demo/main.cpp)
target_link_libraries(lanevm-demo PRIVATE lanevm_demo_scene CLI11::CLI11)
target_compile_definitions(lanevm-demo PRIVATE LANEVM_SAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
if(DEMO_MESA_FOUND)
  target_sources(lanevm-demo PRIVATE demo/MesaRender.cpp demo/MesaGles.cpp demo/MesaProcess.cpp)
  target_link_libraries(lanevm-demo PRIVATE PkgConfig::DEMO_MESA)
  target_compile_definitions(lanevm-demo PRIVATE LANEVM_DEMO_MESA=1)
endif()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_executable(lanevm_raster_tests tests/test_rasterizer.cpp)
  target_link_libraries(lanevm_raster_tests PRIVATE lanevm_raster GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(lanevm_raster_tests)
  # The demo scene at 320x180 against the reviewed reference image, and
  # against Mesa's llvmpipe (skipped, never failed, where Mesa is absent).
  add_test(NAME rasterizer_matches_reference
    COMMAND lanevm-demo --width 320 --height 180 --compare ${CMAKE_CURRENT_SOURCE_DIR}/reference/demo-320x180.png)
  add_test(NAME rasterizer_matches_mesa
    COMMAND lanevm-demo --width 320 --height 180 --compare-mesa ${CMAKE_CURRENT_BINARY_DIR}/mesa-difference.png)
  set_tests_properties(rasterizer_matches_mesa PROPERTIES SKIP_RETURN_CODE 77)
  # The whole scene on one thread and on three: the same colour and depth bits.
  add_test(NAME rasterizer_threads_agree COMMAND lanevm-demo --width 320 --height 180 --compare-threads 3)
  # The precision bug, drawn highp and with mediump emulated: the halves must differ.
  add_test(NAME rasterizer_precision_demo
    COMMAND lanevm-demo --width 256 --height 128 --precision-demo ${CMAKE_CURRENT_BINARY_DIR}/precision.png)
endif()
