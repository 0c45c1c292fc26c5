# Python extension of paradyn, built by scikit-build-core (pip install .).
# The C++ core in core/ builds and tests on its own without this file.
cmake_minimum_required(VERSION 3.18)
project(paradyn_python LANGUAGES CXX)

find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(nanobind CONFIG REQUIRED)

set(PARADYN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(core)

# NOMINSIZE: the batch loop runs in the bindings; -Os, nanobind's default, slows it.
nanobind_add_module(_core NB_STATIC NOMINSIZE bindings/paradyn_core.cpp bindings/csv_format.cpp bindings/forward_kinematics.cpp)
target_link_libraries(_core PRIVATE paradyn::paradyn)
install(TARGETS _core LIBRARY DESTINATION paradyn)
