# What a C++ controller's build does with paradyn: install the core into a
# fresh prefix, build examples/cpp against it with find_package(paradyn), run
# it and check its forces (those of the Python package for the paper's motion).
#   cmake -DBUILD_DIR=<core build> -DEXAMPLE_DIR=<examples/cpp> -DWORK_DIR=<scratch>
#         -DGENERATOR=<generator> -DCXX=<compiler> -P install_example.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
foreach(file include/paradyn/paradyn.hpp lib/cmake/paradyn/paradynConfig.cmake
             lib/cmake/paradyn/paradynConfigVersion.cmake lib/cmake/paradyn/paradynTargets.cmake)
  if(NOT EXISTS "${WORK_DIR}/prefix/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
run("configuring the example" "${CMAKE_COMMAND}" -S "${EXAMPLE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
run("building the example" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("the example" "${WORK_DIR}/build/feed_forward")
message("${output}")
foreach(line "t = 0\\.000 s  force = +75\\.929 +78\\.971 +76\\.147 N"
             "t = 1\\.500 s  force = +115\\.297 +4\\.107 +79\\.104 N"
             "3001 samples at 1 kHz, all ok")
  if(NOT output MATCHES "${line}")
    message(FATAL_ERROR "the example's output has no line matching '${line}'")
  endif()
endforeach()
