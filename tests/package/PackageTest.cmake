# Installs the build into WORK/prefix and builds consumers against what was
# installed, and nothing else: consumer.c with the C compiler through
# pkg-config (lanevm.pc); core/core_consumer.c through lanevm-core.pc, on a
# linked program the installed `lanevm compile` made; cpp/ with CMake
# through find_package(lanevm), which builds cpp/consumer.cpp, the README's
# API example and the core consumer against lanevm::core. The consumers
# draw and check what they draw; the example must print what its comment
# says.
# Then samples/rasterizer, built alone against the install.
# Run by CTest (tests/CMakeLists.txt) with -DBUILD=... -DSOURCE=...
# -DWORK=... -DCC=... -DREADME=... -DSAMPLES=...
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${code}): ${command}\n${out}${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})

file(GLOB_RECURSE pc_files ${prefix}/*/lanevm.pc)
list(LENGTH pc_files found)
if(NOT found EQUAL 1)
  message(FATAL_ERROR "expected one lanevm.pc under ${prefix}, found: ${pc_files}")
endif()
get_filename_component(pc_dir ${pc_files} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
# A C program built through a pkg-config file; its flags and library directory.
function(pc_build package source output)
  execute_process(COMMAND pkg-config --cflags --libs ${package} OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "pkg-config does not find ${package} in ${pc_dir}")
  endif()
  execute_process(COMMAND pkg-config --variable=libdir ${package} OUTPUT_VARIABLE libdir OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run(${CC} -std=c99 -Wall -Werror ${source} ${flags} -Wl,-rpath,${libdir} -o ${output})
endfunction()
pc_build(lanevm ${SOURCE}/consumer.c ${WORK}/c_consumer)
run(${WORK}/c_consumer)

# The core alone: a linked program compiled ahead of time by the installed
# `lanevm compile`, loaded and drawn by a C program that links
# liblanevm_core and nothing of the compiler.
run(${prefix}/bin/lanevm compile ${SOURCE}/core/aot.vert ${SOURCE}/core/aot.frag -o ${WORK}/aot.lvm --strip)
pc_build(lanevm-core ${SOURCE}/core/core_consumer.c ${WORK}/core_consumer)
run(${WORK}/core_consumer ${WORK}/aot.lvm)
execute_process(COMMAND readelf -d ${WORK}/core_consumer OUTPUT_VARIABLE needed)
if(NOT needed MATCHES "liblanevm_core[.]so" OR needed MATCHES "liblanevm[.]so")
  message(FATAL_ERROR "the core consumer should need liblanevm_core.so and not liblanevm.so:\n${needed}")
endif()
# Neither needed nor linked in: no glslang or SPIRV-Tools symbol at all.
file(GLOB_RECURSE core_library ${prefix}/*/liblanevm_core.so.*.*.*)
execute_process(COMMAND readelf -d ${core_library} OUTPUT_VARIABLE needed)
execute_process(COMMAND nm -C ${core_library} OUTPUT_VARIABLE symbols ERROR_QUIET)
if(needed MATCHES "glslang|SPIRV" OR symbols MATCHES "glslang::|spvtools::")
  message(FATAL_ERROR "liblanevm_core.so holds or needs the compiler:\n${needed}")
endif()

# The README's example: the first C++ block after "## The embedding API",
# and what its last line's comment says it prints.
file(READ ${README} readme)
string(FIND "${readme}" "## The embedding API" at)
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```cpp\n" begin)
string(FIND "${readme}" "\n```\n" end)
if(at EQUAL -1 OR begin EQUAL -1 OR end LESS begin)
  message(FATAL_ERROR "no C++ example in the README's API section")
endif()
math(EXPR begin "${begin} + 7")
math(EXPR length "${end} - ${begin} + 1")
string(SUBSTRING "${readme}" ${begin} ${length} example)
file(WRITE ${WORK}/readme_example.cpp "${example}")
string(REGEX MATCH "// ([^\n]*)\n}\n$" comment "${example}")
set(expected "${CMAKE_MATCH_1}")
string(REGEX MATCHALL "\n" lines "${example}")
list(LENGTH lines lines)
if(lines GREATER 20 OR expected STREQUAL "")
  message(FATAL_ERROR "the README's example has ${lines} lines (at most 20) and its last statement's comment "
                      "must say what it prints:\n${example}")
endif()

run(${CMAKE_COMMAND} -S ${SOURCE}/cpp -B ${WORK}/cpp -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_STANDARD=17
    -DREADME_EXAMPLE=${WORK}/readme_example.cpp)
run(${CMAKE_COMMAND} --build ${WORK}/cpp)
run(${WORK}/cpp/cpp_consumer)
run(${WORK}/cpp/core_consumer ${WORK}/aot.lvm)
run(${WORK}/cpp/readme_example)
string(STRIP "${output}" output)
if(NOT output STREQUAL expected)
  message(FATAL_ERROR "the README's example printed '${output}', its comment says '${expected}'")
endif()

# The rasterizer sample, on its own against the installed package: it
# builds from what is installed and draws the demo scene as the in-tree
# build draws it.
run(${CMAKE_COMMAND} -S ${SAMPLES}/rasterizer -B ${WORK}/rasterizer -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/rasterizer --target lanevm-demo -j 2)
run(${WORK}/rasterizer/lanevm-demo --width 320 --height 180 --samples ${SAMPLES}
    --compare ${SAMPLES}/rasterizer/reference/demo-320x180.png)
