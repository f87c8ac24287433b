# Installs the build into WORK/prefix and builds two consumers against what
# was installed, and nothing else: consumer.c with the C compiler through
# pkg-config, cpp/ with CMake through find_package(lanevm). Each draws
# 1,000 vertices and checks them. Run by CTest (tests/CMakeLists.txt) with
# -DBUILD=... -DSOURCE=... -DWORK=... -DCC=...
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${code}): ${command}\n${out}${err}")
  endif()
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
execute_process(COMMAND pkg-config --cflags --libs lanevm OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "pkg-config does not find lanevm in ${pc_dir}")
endif()
execute_process(COMMAND pkg-config --variable=libdir lanevm OUTPUT_VARIABLE libdir OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${CC} -std=c99 -Wall -Werror ${SOURCE}/consumer.c ${flags} -Wl,-rpath,${libdir} -o ${WORK}/c_consumer)
run(${WORK}/c_consumer)

run(${CMAKE_COMMAND} -S ${SOURCE}/cpp -B ${WORK}/cpp -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_STANDARD=17)
run(${CMAKE_COMMAND} --build ${WORK}/cpp)
run(${WORK}/cpp/cpp_consumer)
