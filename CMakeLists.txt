# Python extension of paradyn, built by scikit-build-core (pip install .).
# The C++ core in core/ builds and tests on its own without this file.
cmake_minimum_required(VERSION 3.18)
project(paradyn_python LANGUAGES CXX)

find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(nanobind CONFIG REQUIRED)

# On x86-64, the core and bindings are built twice: for any x86-64 CPU, and
# for x86-64-v3 (AVX2, FMA), about 15 % faster per sample; paradyn/_core.py
# imports the second when the CPU has those instructions.
include(CheckCXXCompilerFlag)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  check_cxx_compiler_flag(-march=x86-64-v3 PARADYN_COMPILER_HAS_X86_64_V3)
endif()
set(PARADYN_BUILD_X86_64_V3 ${PARADYN_COMPILER_HAS_X86_64_V3} CACHE BOOL "" FORCE)
set(PARADYN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(core)

# NOMINSIZE: the batch loop runs in the bindings; -Os, nanobind's default,
# slows it. Each build has its own nanobind domain, so both can be loaded.
function(paradyn_add_extension name core)
  nanobind_add_module(${name} NB_STATIC NOMINSIZE NB_DOMAIN ${name}
                      bindings/paradyn_core.cpp bindings/csv_format.cpp bindings/forward_kinematics.cpp)
  target_compile_definitions(${name} PRIVATE PARADYN_EXTENSION=${name})
  target_link_libraries(${name} PRIVATE ${core})
  paradyn_scalar_code(${name})
  install(TARGETS ${name} LIBRARY DESTINATION paradyn)
endfunction()

paradyn_add_extension(_core_baseline paradyn::paradyn)
if(PARADYN_BUILD_X86_64_V3)
  paradyn_add_extension(_core_x86_64_v3 paradyn::paradyn_x86_64_v3)
  target_compile_options(_core_x86_64_v3 PRIVATE -march=x86-64-v3)
endif()
