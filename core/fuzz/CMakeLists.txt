# libFuzzer target for the core's entry points, built with clang and the
# address and undefined-behaviour sanitizers:
#   CXX=clang++ cmake -S core/fuzz -B build/fuzz && cmake --build build/fuzz
#   build/fuzz/fuzz_evaluate -max_total_time=60
cmake_minimum_required(VERSION 3.18)
project(paradyn_fuzz LANGUAGES CXX)

set(CMAKE_BUILD_TYPE RelWithDebInfo)
set(SANITIZERS "-fsanitize=address,undefined -fno-sanitize-recover=all")
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${SANITIZERS} -fsanitize=fuzzer-no-link")
set(PARADYN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(.. paradyn)

add_executable(fuzz_evaluate fuzz_evaluate.cpp)
target_link_libraries(fuzz_evaluate PRIVATE paradyn::paradyn)
separate_arguments(SANITIZER_LIST UNIX_COMMAND "${SANITIZERS}")
target_link_options(fuzz_evaluate PRIVATE -fsanitize=fuzzer ${SANITIZER_LIST})
