find_package(benchmark REQUIRED)

# The scenes, by GL name, and a tool that writes one as `lanevm run`'s
# DATA.json, for runs outside the benchmarks (make test-arm64).
add_library(lanevm_scenes STATIC Scenes.cpp)
target_include_directories(lanevm_scenes PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(lanevm_scene_data SceneData.cpp)
target_link_libraries(lanevm_scene_data PRIVATE lanevm_scenes nlohmann_json::nlohmann_json)

# What both benchmark binaries share: the scenes, drawn through the public API.
add_library(lanevm_bench_support STATIC BenchSupport.cpp FragmentScenes.cpp)
target_link_libraries(lanevm_bench_support PUBLIC lanevm_scenes lanevm_runtime benchmark::benchmark)
target_include_directories(lanevm_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(lanevm_bench_support PUBLIC LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One binary, so that every lanevm and native figure of a run comes from the same run.
add_executable(lanevm_bench NativeScalar.cpp NativeAvx2.cpp bench_api.cpp bench_backends.cpp bench_compile.cpp
                            bench_divergence.cpp bench_fetch.cpp bench_fragments.cpp bench_interpreter.cpp bench_profile.cpp
                            bench_tools.cpp)
# bench_interpreter measures the interpreter beneath the API, and the
# native AVX2 baseline borrows the VM's lane maths: those two see the internals.
target_link_libraries(lanevm_bench PRIVATE lanevm_bench_support lanevm_compiler lanevm_vm nlohmann_json::nlohmann_json
                                   benchmark::benchmark_main)
# The native AVX2 baseline alone is built for AVX2 (and may fuse into FMA).
set_source_files_properties(NativeAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast")

# Mesa's llvmpipe and softpipe on the same scenes, when EGL and GLES 3 are
# installed (Debian: libegl-dev, libgles-dev, libgl1-mesa-dri). Without
# them the benchmark report says the Mesa peers were skipped.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(MESA_PEERS IMPORTED_TARGET egl glesv2)
endif()
if(MESA_PEERS_FOUND)
  # The EGL set-up is the rasterizer demo's, which draws on Mesa too.
  add_executable(lanevm_mesa_bench mesa/MesaBench.cpp ${PROJECT_SOURCE_DIR}/samples/rasterizer/demo/MesaGles.cpp)
  target_include_directories(lanevm_mesa_bench PRIVATE ${PROJECT_SOURCE_DIR}/samples/rasterizer/demo)
  target_link_libraries(lanevm_mesa_bench PRIVATE lanevm_bench_support PkgConfig::MESA_PEERS)
else()
  message(STATUS "lanevm: EGL or GLES headers absent; the Mesa peer benchmark is not built")
endif()
