# The paradyn C++ core: a standalone library with its own tests.
cmake_minimum_required(VERSION 3.18)
project(paradyn VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(CMakeDependentOption)
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PARADYN_TOP_LEVEL)
option(PARADYN_BUILD_TESTS "Build the C++ unit tests" ${PARADYN_TOP_LEVEL})

# Eigen: a system Eigen, or else the one PyPI's cmeel-eigen installs for the
# Python interpreter (Python_EXECUTABLE). PARADYN_CMEEL_EIGEN takes cmeel-eigen's
# alone, whatever the system has: the Python extension's build (whose
# build-system.requires pins cmeel-eigen) and ./run-tests and bench/run (which
# take the one pinned in the test extras) set it, so that every build of the
# core uses the same Eigen.
option(PARADYN_CMEEL_EIGEN "Take Eigen from the Python interpreter's cmeel-eigen package, never the system's" OFF)
if(NOT PARADYN_CMEEL_EIGEN)
  find_package(Eigen3 3.3 NO_MODULE QUIET)
  set(_paradyn_no_system_eigen " and none on the system")
endif()
if(NOT Eigen3_FOUND)
  find_package(Python COMPONENTS Interpreter REQUIRED)
  # The cmeel prefix of each folder of Python's sys.path that has one, in
  # its order, joined by the path separator.
  execute_process(COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
                  OUTPUT_VARIABLE CMEEL_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT WIN32)
    string(REPLACE ":" ";" CMEEL_PREFIX "${CMEEL_PREFIX}")
  endif()
  find_package(Eigen3 3.3 NO_MODULE QUIET PATHS ${CMEEL_PREFIX} NO_DEFAULT_PATH)
  if(NOT Eigen3_FOUND)
    message(FATAL_ERROR "paradyn: no Eigen 3.3 or later: no cmeel-eigen for ${Python_EXECUTABLE}"
                        "${_paradyn_no_system_eigen}. pip install .[test] installs the cmeel-eigen "
                        "that the Python extension is built with.")
  endif()
endif()
message(STATUS "paradyn: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")

# Scalar code for 3-vectors and 3x3 matrices, which fill no SIMD register:
# packing them in pairs (Eigen's vectorisation of unaligned fixed-size
# objects, the compiler's vectorisers) costs more in shuffles and
# store-forwarding stalls than it saves; scalar code takes 12-17 % less time
# per sample (docs/performance.md). Alignment, hence the ABI, is unchanged.
function(paradyn_scalar_code target)
  target_compile_definitions(${target} PRIVATE EIGEN_UNALIGNED_VECTORIZE=0)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -fno-tree-vectorize -fno-tree-slp-vectorize)
  endif()
endfunction()

find_package(Threads REQUIRED)

function(paradyn_add_core_library target)
  add_library(${target}
    src/paper.cpp
    src/model.cpp
    src/data.cpp
    src/positions.cpp
    src/leg_orientations.cpp
    src/velocities.cpp
    src/accelerations.cpp
    src/inverse_dynamics.cpp
    src/regressor.cpp
    src/evaluate.cpp
    src/batch.cpp
    src/energy.cpp
    src/mass_matrix.cpp
    src/forward_dynamics.cpp
    src/stiffness.cpp
    src/control.cpp
    src/newton_euler.cpp
    src/diagnostics.cpp
    src/limits.cpp
    src/forward_kinematics.cpp
    src/forward_rates.cpp
    src/assembly_modes.cpp
    src/assembly_search.cpp
    src/workspace.cpp
    src/payload.cpp
  )
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  # Threads: run_batch splits a batch over threads (parallel.hpp).
  target_link_libraries(${target} PUBLIC Eigen3::Eigen Threads::Threads)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror=switch)
  endif()
  paradyn_scalar_code(${target})
endfunction()

paradyn_add_core_library(paradyn)
add_library(paradyn::paradyn ALIAS paradyn)

# The compiler options of the build for an x86-64 level (v3: AVX2 and FMA;
# v4: AVX-512). v4 is tuned for an AVX-512 core: with the generic tuning it
# runs no faster than v3, with this one 8 % faster (docs/performance.md).
function(paradyn_x86_64_options level out)
  set(options -march=x86-64-${level})
  if(level STREQUAL "v4")
    list(APPEND options -mtune=skylake-avx512)
  endif()
  set(${out} ${options} PARENT_SCOPE)
endfunction()

# The same library for these x86-64 levels too, as
# paradyn::paradyn_x86_64_<level>, for a build that chooses among them at
# run time, as the Python extension does.
set(PARADYN_X86_64_LEVELS "" CACHE STRING "x86-64 levels (v3, v4) to also build the core for")
foreach(level IN LISTS PARADYN_X86_64_LEVELS)
  paradyn_add_core_library(paradyn_x86_64_${level})
  paradyn_x86_64_options(${level} options)
  target_compile_options(paradyn_x86_64_${level} PRIVATE ${options})
  add_library(paradyn::paradyn_x86_64_${level} ALIAS paradyn_x86_64_${level})
endforeach()

# cmake --install: the headers, the library and the CMake package
# (find_package(paradyn) gives paradyn::paradyn). Off inside another build,
# such as the Python extension's.
option(PARADYN_INSTALL "Install the headers, the library and its CMake package" ${PARADYN_TOP_LEVEL})
if(PARADYN_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(PARADYN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/paradyn)
  install(TARGETS paradyn EXPORT paradynTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/paradyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT paradynTargets NAMESPACE paradyn:: DESTINATION ${PARADYN_CMAKE_DIR})
  configure_package_config_file(cmake/paradynConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/paradynConfig.cmake
                                INSTALL_DESTINATION ${PARADYN_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/paradynConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/paradynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/paradynConfigVersion.cmake
          DESTINATION ${PARADYN_CMAKE_DIR})
endif()

if(PARADYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(paradyn_tests
    tests/test_model.cpp
    tests/test_kinematics.cpp
    tests/test_dynamics.cpp
    tests/test_dynamics_in_coordinates.cpp
    tests/test_stiffness.cpp
    tests/test_control.cpp
    tests/test_newton_euler.cpp
    tests/test_diagnostics.cpp
    tests/test_fast_atan2.cpp
    tests/test_newton.cpp
    tests/test_forward_kinematics.cpp
    tests/test_assembly_modes.cpp
    tests/test_assembly_search.cpp
    tests/test_workspace.cpp
    tests/test_allocation.cpp
    tests/test_threads.cpp
    tests/test_batch.cpp
    tests/test_regressor.cpp
    tests/test_derivatives.cpp
    tests/test_pack.cpp
  )
  target_link_libraries(paradyn_tests PRIVATE paradyn GTest::gtest_main Threads::Threads)
  include(GoogleTest)
  gtest_discover_tests(paradyn_tests)

  if(PARADYN_INSTALL)
    add_test(NAME install_and_build_the_cpp_example
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                     -DEXAMPLE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../examples/cpp
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_example
                     -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_example.cmake)
  endif()
endif()
