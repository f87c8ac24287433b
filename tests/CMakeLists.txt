# The tests that need nothing but the VM: in a core-only build (make
# test-arm64) they are all there is, run on every backend the target has.
set(VM_TESTS test_opcodes.cpp)
if(LANEVM_CORE_ONLY)
  add_executable(lanevm_vm_tests ${VM_TESTS})
  target_link_libraries(lanevm_vm_tests PRIVATE lanevm_vm GTest::gtest_main)
  target_include_directories(lanevm_vm_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(lanevm_vm_tests PRIVATE LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME vm_tests COMMAND lanevm_vm_tests)
  return()
endif()

find_package(GTest REQUIRED)

# ThreadSanitizer runs only the threaded tests (make sanitize-thread): a
# binary of their own, so that the TSan build compiles no other test file.
if(LANEVM_SANITIZE STREQUAL "thread")
  add_executable(lanevm_thread_tests test_threads.cpp)
  target_link_libraries(lanevm_thread_tests PRIVATE lanevm_runtime lanevm_vm GTest::gtest_main)
  target_include_directories(lanevm_thread_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(lanevm_thread_tests PRIVATE LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

add_executable(lanevm_tests
  ${VM_TESTS}
  test_api.cpp
  test_assembler.cpp
  test_appendix_a.cpp
  test_access_chains.cpp
  test_backends.cpp
  test_bad_input.cpp
  test_builtins.cpp
  test_compiler_passes.cpp
  test_control_flow.cpp
  test_deqp.cpp
  test_frontend.cpp
  test_inspect.cpp
  test_hostile.cpp
  test_fuzz_regressions.cpp
  test_limits.cpp
  test_lowering.cpp
  test_packing.cpp
  test_plane_api.cpp
  test_runaway.cpp
  test_plane_path.cpp
  test_precision.cpp
  test_preprocessor.cpp
  test_reflection.cpp
  test_seed_shaders.cpp
  test_threads.cpp
  test_uniform_branches.cpp
  test_verifier.cpp
  test_vertex_fetch.cpp
  test_webgl1.cpp
)
target_link_libraries(lanevm_tests PRIVATE lanevm_compiler lanevm_conform lanevm_fuzz_targets lanevm_runtime lanevm_vm
                      nlohmann_json::nlohmann_json SPIRV-Tools-static GTest::gtest_main)
# White-box tests read the internal headers of every library.
target_include_directories(lanevm_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lanevm_tests PRIVATE
  LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
# Every compile in the tests checks the IR's invariants after each pass.
gtest_discover_tests(lanevm_tests PROPERTIES ENVIRONMENT LANEVM_VALIDATE_IR=1)

# The public C header, used from C.
add_executable(lanevm_c_api_test test_c_api.c)
set_target_properties(lanevm_c_api_test PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(lanevm_c_api_test PRIVATE lanevm_runtime)
add_test(NAME c_api COMMAND lanevm_c_api_test)

# The installed package, used from outside by a C and a C++ consumer. A
# sanitized library needs the sanitizer's runtime in every consumer, so
# this runs in the plain builds (make test, CI's first step).
if(NOT LANEVM_SANITIZE)
  add_test(NAME installed_package
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package -DCC=${CMAKE_C_COMPILER} -DREADME=${PROJECT_SOURCE_DIR}/README.md
            -DSAMPLES=${PROJECT_SOURCE_DIR}/samples
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package/PackageTest.cmake)
endif()

# The command line: exit codes and what it prints.
set(LANEVM_CLI $<TARGET_FILE:lanevm>)
set(SHADERS ${PROJECT_SOURCE_DIR}/samples/shaders)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli_compile_seed COMMAND ${LANEVM_CLI} compile ${SHADERS}/fixed_function.vert)
add_test(NAME cli_reflect COMMAND ${LANEVM_CLI} compile ${SHADERS}/spot_light.vert --reflect)
set_tests_properties(cli_reflect PROPERTIES PASS_REGULAR_EXPRESSION "light\\.spot_direction +highp +vec3")
add_test(NAME cli_spirv_dis COMMAND ${LANEVM_CLI} compile ${SHADERS}/transform.vert --spirv-dis)
set_tests_properties(cli_spirv_dis PROPERTIES PASS_REGULAR_EXPRESSION "OpMatrixTimesVector")
add_test(NAME cli_stage_option COMMAND ${LANEVM_CLI} compile ${BAD}/no_extension.glsl --stage frag)
# The IR after a pass, and the preshader's part in it.
add_test(NAME cli_print_after COMMAND ${LANEVM_CLI} compile ${SHADERS}/spot_light.vert --print-after=preshader)
set_tests_properties(cli_print_after PROPERTIES PASS_REGULAR_EXPRESSION
                     "; ---- after preshader\n; registers: [0-9]+ constant, [0-9]+ uniform.*; preshader\n")
add_test(NAME cli_print_after_no_preshader
         COMMAND ${LANEVM_CLI} compile ${SHADERS}/spot_light.vert --print-after=register-allocation --no-preshader)
set_tests_properties(cli_print_after_no_preshader PROPERTIES PASS_REGULAR_EXPRESSION "; 0 derived\n"
                     FAIL_REGULAR_EXPRESSION "; preshader")

# A command line that must exit with CODE and, if given, print STDERR on
# standard error (checked by a wrapper, since CTest sees only pass or fail).
function(add_tool_exit_test tool name code stderr)
  list(JOIN ARGN ";" args)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCMD=${tool} "-DARGS=${args}" -DEXPECT_CODE=${code} "-DEXPECT_STDERR=${stderr}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
function(add_exit_test name code stderr)
  add_tool_exit_test(${LANEVM_CLI} ${name} ${code} "${stderr}" ${ARGN})
endfunction()

# Exit code 1 with FILE:LINE:COL on a compile error.
add_exit_test(cli_error_exit_code 1 "while_loop.vert:4:5: error: GLSL ES 1.00 Appendix A: while loops"
              compile ${BAD}/while_loop.vert)
add_exit_test(cli_relaxed_accepts_while 0 "" compile ${BAD}/while_loop.vert --relaxed)
add_exit_test(cli_usage_exit_code 2 "" compile --no-such-flag)
add_exit_test(cli_unknown_stage_exit_code 2 "cannot tell the stage" compile ${BAD}/no_extension.glsl)
add_exit_test(cli_missing_file_exit_code 1 "cannot read the file" compile ${BAD}/does_not_exist.vert)

# compile -o, disasm and run, on GLSL and on .lvm files.
set(LVM ${CMAKE_CURRENT_BINARY_DIR}/transform.lvm)
add_test(NAME cli_compile_to_lvm COMMAND ${LANEVM_CLI} compile ${SHADERS}/transform.vert -o ${LVM})
set_tests_properties(cli_compile_to_lvm PROPERTIES FIXTURES_SETUP transform_lvm
                     PASS_REGULAR_EXPRESSION "bytecode [0-9]+ bytes .*SPIR-V [0-9]+ bytes")
add_test(NAME cli_disasm_lvm COMMAND ${LANEVM_CLI} disasm ${LVM})
set_tests_properties(cli_disasm_lvm PROPERTIES FIXTURES_REQUIRED transform_lvm
                     PASS_REGULAR_EXPRESSION "line 15: gl_Position = u_mvp_matrix \\* a_position;\n +12  dp4 out4, u0, u4, u8, u12, in4, in5, in6, in7")
add_test(NAME cli_disasm_source COMMAND ${LANEVM_CLI} disasm ${SHADERS}/spot_light.vert)
set_tests_properties(cli_disasm_source PROPERTIES
                     PASS_REGULAR_EXPRESSION "; line 69: if \\(spot_factor >= cos\\(radians\\(light.spot_cutoff_angle\\)\\)\\)")
add_test(NAME cli_run COMMAND ${LANEVM_CLI} run ${SHADERS}/transform.vert --input ${BAD}/transform.json)
set_tests_properties(cli_run PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"gl_Position\": \\[\\[2.1, 4.2, 6.3, 1\\], \\[0.1, 0.2, 0.3, 1\\]\\]")
add_test(NAME cli_run_lvm COMMAND ${LANEVM_CLI} run ${LVM} --input ${BAD}/transform.json --backend scalar)
set_tests_properties(cli_run_lvm PROPERTIES FIXTURES_REQUIRED transform_lvm
                     PASS_REGULAR_EXPRESSION "\"v_color\": \\[\\[1, 0, 0, 1\\], \\[0, 1, 0, 1\\]\\]")
# docs/tools.md's examples of lanevm profile and lanevm trace (on the generic
# backend, which every CPU has: the trip counts and the traced values are
# the same on every backend).
set(TOOLS_SAMPLE ${PROJECT_SOURCE_DIR}/samples/tools)
add_test(NAME tools_profile_example COMMAND ${LANEVM_CLI} profile ${TOOLS_SAMPLE}/lights.vert
                                            --input ${TOOLS_SAMPLE}/lights.json --backend generic)
set_tests_properties(tools_profile_example PROPERTIES PASS_REGULAR_EXPRESSION
                     "line   14 +[0-9]+ +64 +0 +1\\.97 +4 +0")
add_test(NAME tools_trace_example COMMAND ${LANEVM_CLI} trace ${TOOLS_SAMPLE}/lights.vert
                                          --input ${TOOLS_SAMPLE}/lights.json --backend generic --vertex 3)
set_tests_properties(tools_trace_example PROPERTIES PASS_REGULAR_EXPRESSION
                     "diffuse = 1\\.429119.*skipped for vertex 3.*color = \\(1\\.992454, 1\\.992454, 1\\.992454\\)")
# DATA.json's textures (docs/tools.md): a 2D texture with generated
# mipmaps and a cube map, inline, rows from the bottom; and what a
# mistake in one says.
add_test(NAME tools_run_textures COMMAND ${LANEVM_CLI} run ${TOOLS_SAMPLE}/textured.vert
                                         --input ${TOOLS_SAMPLE}/textured.json)
set_tests_properties(tools_run_textures PROPERTIES PASS_REGULAR_EXPRESSION
                     "\"color\": \\[\\[1, 0, 0, 1\\], \\[0, 1, 0, 1\\], \\[0, 0, 1, 1\\], \\[1, 1, 1, 0\\]\\],\n  \"mipmapped\": \\[\\[0\\.5019608, 0\\.5019608, 0\\.5019608, 0\\.7490196\\].*\"reflected\": \\[\\[1, 0, 0, 1\\], \\[0, 0\\.5, 0, 1\\], \\[0, 0, 1, 1\\], \\[0, 0, 0\\.5, 1\\]\\]")
add_test(NAME tools_run_shadow_and_3d COMMAND ${LANEVM_CLI} run ${TOOLS_SAMPLE}/shadow.vert
                                             --input ${TOOLS_SAMPLE}/shadow.json)
set_tests_properties(tools_run_shadow_and_3d PROPERTIES PASS_REGULAR_EXPRESSION
                     "\"lit\": \\[0, 1\\],\n  \"volume\": \\[\\[0, 1, 0, 1\\], \\[0, 1, 0, 1\\]\\]")
add_exit_test(cli_run_bad_texels 1 "rgba8 components are whole numbers from 0 to 255"
              run ${TOOLS_SAMPLE}/textured.vert --input ${BAD}/bad_texels.json)
add_exit_test(cli_run_short_texels 1 "textures.s.texels must list 4 texels (2 by 2, rows from the bottom)"
              run ${TOOLS_SAMPLE}/textured.vert --input ${BAD}/short_texels.json)
add_exit_test(cli_run_unknown_sampler 1 "no sampler named 't'"
              run ${TOOLS_SAMPLE}/textured.vert --input ${BAD}/unknown_sampler.json)
add_exit_test(cli_run_cube_without_faces 1 "textures.sky.faces must list six faces"
              run ${TOOLS_SAMPLE}/textured.vert --input ${BAD}/cube_without_faces.json)
add_exit_test(cli_trace_past_the_draw 2 "--vertex 64: the draw has 64 invocations"
              trace ${TOOLS_SAMPLE}/lights.vert --input ${TOOLS_SAMPLE}/lights.json --vertex 64)
add_exit_test(cli_profile_on_scalar 1 "the scalar backend runs no batches to profile or trace"
              profile ${TOOLS_SAMPLE}/lights.vert --input ${TOOLS_SAMPLE}/lights.json --backend scalar)
add_exit_test(cli_run_bad_uniform 1 "uniform 'u_mvp_matrix' is a mat4: expected 16 numbers, got 2"
              run ${SHADERS}/transform.vert --input ${BAD}/bad_uniform.json)
add_exit_test(cli_run_unknown_attribute 1 "no input named 'a_positon' (inputs: a_color, a_position)"
              run ${SHADERS}/transform.vert --input ${BAD}/bad_attribute.json)
add_exit_test(cli_run_loop_budget 1 "ran more than 100 loop iterations"
              run ${BAD}/runaway.vert --input ${BAD}/runaway.json --max-loop-iterations 100)
add_exit_test(cli_run_draw_too_large 1 "'count' is 1000000000000, more than the 16777216 this command runs"
              run ${SHADERS}/transform.vert --input ${BAD}/huge_count.json)
add_exit_test(cli_corrupt_lvm 1 "corrupt.lvm: error: unsupported .lvm format version" disasm ${BAD}/corrupt.lvm)

# lanevm-run-lvm, the core library alone: the same outputs as `lanevm
# run`, byte for byte, and a clear error for each kind of bad input.
set(RUN_LVM $<TARGET_FILE:lanevm-run-lvm>)
add_test(NAME run_lvm_matches_lanevm_run
  COMMAND ${CMAKE_COMMAND} -DRUN_LVM=${RUN_LVM} -DCLI=${LANEVM_CLI} -DLVM=${LVM} -DSOURCE=${SHADERS}/transform.vert
          -DDATA=${BAD}/transform.json -P ${CMAKE_CURRENT_SOURCE_DIR}/run_lvm_matches.cmake)
set_tests_properties(run_lvm_matches_lanevm_run PROPERTIES FIXTURES_REQUIRED transform_lvm)
add_tool_exit_test(${RUN_LVM} run_lvm_usage 2 "usage: lanevm-run-lvm PROGRAM.lvm DATA.json")
add_tool_exit_test(${RUN_LVM} run_lvm_corrupt 1 "corrupt.lvm: unsupported .lvm format version"
                   ${BAD}/corrupt.lvm ${BAD}/transform.json)
add_tool_exit_test(${RUN_LVM} run_lvm_missing_data 1 "cannot read ${BAD}/absent.json" ${LVM} ${BAD}/absent.json)
add_tool_exit_test(${RUN_LVM} run_lvm_bad_uniform 1 "uniform 'u_mvp_matrix' is a mat4: expected 16 numbers, got 2"
                   ${LVM} ${BAD}/bad_uniform.json)
add_tool_exit_test(${RUN_LVM} run_lvm_huge_count 1 "'count' is 1000000000000, more than the 1048576 this command runs"
                   ${LVM} ${BAD}/huge_count.json)
add_tool_exit_test(${RUN_LVM} run_lvm_unknown_backend 1 "unknown backend 'mmx'" ${LVM} ${BAD}/transform.json mmx)
add_tool_exit_test(${RUN_LVM} run_lvm_not_json 1 "is not a JSON object" ${LVM} ${BAD}/while_loop.vert)
set_tests_properties(run_lvm_missing_data run_lvm_bad_uniform run_lvm_huge_count run_lvm_unknown_backend
                     run_lvm_not_json PROPERTIES FIXTURES_REQUIRED transform_lvm)

# The docs' opcode list comes from the opcode table.
add_test(NAME docs_opcode_table
  COMMAND ${CMAKE_COMMAND} -DCMD=${LANEVM_CLI} -DREADME=${PROJECT_SOURCE_DIR}/vm/README.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_opcode_docs.cmake)

# The dEQP shader-library cases on every backend (skipped when absent).
# dEQP's GLES2 library on every backend, and its GLES3 library on the best
# (it is 2.5 times larger; the backends' agreement is the GLES2 run's and
# make test-arm64's to show).
# Under the sanitizers the best backend only: the Release run compares them
# all, and five runs under ASan cost CI most of a minute.
if(LANEVM_SANITIZE)
  set(DEQP_BACKENDS "")
else()
  set(DEQP_BACKENDS --all-backends)
endif()
add_test(NAME deqp_conformance
  COMMAND ${CMAKE_COMMAND} -DCMD=${LANEVM_CLI} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DENV_VAR=LANEVM_DEQP_DIR
          -DDEFAULT_DIR=${PROJECT_SOURCE_DIR}/../shared/deqp-gles2 "-DARGS=${DEQP_BACKENDS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_conform.cmake)
add_test(NAME deqp_conformance_gles3
  COMMAND ${CMAKE_COMMAND} -DCMD=${LANEVM_CLI} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DENV_VAR=LANEVM_DEQP_GLES3_DIR
          -DDEFAULT_DIR=${PROJECT_SOURCE_DIR}/../shared/deqp-gles3 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_conform.cmake)
# The GLES2 cases again with mediump and lowp emulated: they pass as they
# do on a phone, but for those that need more of lowp than its minimum.
add_test(NAME deqp_conformance_emulated_precision
  COMMAND ${CMAKE_COMMAND} -DCMD=${LANEVM_CLI} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DENV_VAR=LANEVM_DEQP_DIR
          -DDEFAULT_DIR=${PROJECT_SOURCE_DIR}/../shared/deqp-gles2 "-DARGS=--precision emulate"
          -DEXPECTED=${PROJECT_SOURCE_DIR}/conform/expected-failures-emulated-precision.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_conform.cmake)
set_tests_properties(deqp_conformance deqp_conformance_gles3 deqp_conformance_emulated_precision
                     PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: no dEQP cases"
                     ENVIRONMENT LANEVM_VALIDATE_IR=1)
