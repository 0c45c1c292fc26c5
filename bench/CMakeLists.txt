# The C++ benchmark of the paradyn core, in a build of its own (bench/run
# configures it under build/). PARADYN_BENCH_MARCH tunes the core and the
# benchmark for this CPU; nothing else is ever built with it, and no
# Pinocchio C++ is linked here (bench/bench.py uses Pinocchio from Python).
cmake_minimum_required(VERSION 3.18)
project(paradyn_bench LANGUAGES CXX)

set(CMAKE_BUILD_TYPE Release)
set(PARADYN_BENCH_MARCH "native" CACHE STRING "-march= of the core and the benchmark (empty: the default flags)")
if(PARADYN_BENCH_MARCH)
  set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -march=${PARADYN_BENCH_MARCH}")
endif()

set(PARADYN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(../core paradyn)

add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE paradyn::paradyn)
target_compile_definitions(bench_core PRIVATE PARADYN_BENCH_MARCH="${PARADYN_BENCH_MARCH}")
