# Python extension of paradyn, built by scikit-build-core (pip install .).
# The C++ core in core/ builds and tests on its own without this file.
cmake_minimum_required(VERSION 3.18)
project(paradyn_python LANGUAGES CXX)

find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(nanobind CONFIG REQUIRED)

# On x86-64, the core and bindings are built for any x86-64 CPU and, as far
# as the compiler can, for x86-64-v3 (AVX2, FMA) and x86-64-v4 (AVX-512),
# each faster per sample; paradyn/_core.py imports the fastest the CPU runs.
# -DPARADYN_X86_64_LEVELS= (empty) builds the baseline alone.
include(CheckCXXCompilerFlag)
set(levels "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT CMAKE_OSX_ARCHITECTURES)
  foreach(level v3 v4)
    check_cxx_compiler_flag(-march=x86-64-${level} PARADYN_COMPILER_HAS_X86_64_${level})
    if(PARADYN_COMPILER_HAS_X86_64_${level})
      list(APPEND levels ${level})
    endif()
  endforeach()
endif()
set(PARADYN_X86_64_LEVELS "${levels}" CACHE STRING "x86-64 levels (v3, v4) to build the extension for too")
# Each extension keeps its core's symbols to itself: no build of the core
# (nor of its Eigen code) can be bound to another's, whatever the dlopen flags.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(PARADYN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
# Eigen from the cmeel-eigen of build-system.requires, never a system Eigen:
# the version that ./run-tests and bench/run build the core with too.
set(PARADYN_CMEEL_EIGEN ON CACHE BOOL "" FORCE)
add_subdirectory(core)

# NOMINSIZE: the bindings take the build's optimisation level, as the core
# does, not nanobind's default -Os. Each build has its own nanobind domain,
# so that all can be loaded in one process.
function(paradyn_add_extension name core)
  nanobind_add_module(${name} NB_STATIC NOMINSIZE NB_DOMAIN ${name}
                      bindings/paradyn_core.cpp bindings/model.cpp bindings/inverse_model.cpp
                      bindings/forward_kinematics.cpp bindings/dynamics.cpp bindings/stiffness.cpp
                      bindings/csv_format.cpp)
  target_compile_definitions(${name} PRIVATE PARADYN_EXTENSION=${name})
  target_link_libraries(${name} PRIVATE ${core})
  paradyn_scalar_code(${name})
  install(TARGETS ${name} LIBRARY DESTINATION paradyn)
endfunction()

paradyn_add_extension(_core_baseline paradyn::paradyn)
foreach(level IN LISTS PARADYN_X86_64_LEVELS)
  paradyn_add_extension(_core_x86_64_${level} paradyn::paradyn_x86_64_${level})
  paradyn_x86_64_options(${level} options)
  target_compile_options(_core_x86_64_${level} PRIVATE ${options})
endforeach()
