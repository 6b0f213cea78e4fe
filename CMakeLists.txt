# glossa — articulatory speech synthesis: score → λ commands → FEM tongue → area function → sound.
cmake_minimum_required(VERSION 3.25)
project(glossa VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(GLOSSA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLOSSA_WERROR "Treat warnings as errors" OFF)
option(GLOSSA_BUILD_TESTS "Build the tests" ON)
option(GLOSSA_BUILD_BENCHMARKS "Build the benchmarks" ON)

# Warnings and sanitizers for every glossa target, through one interface target.
add_library(glossa_warnings INTERFACE)
target_compile_options(glossa_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${GLOSSA_WERROR}>:-Werror>)
if(GLOSSA_SANITIZE)
  target_compile_options(glossa_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(glossa_warnings INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer targets of the readers (tests/fuzz, tools/scripts/fuzz.sh): clang++ only, a build of its own.
option(GLOSSA_FUZZ "Build the libFuzzer targets (clang++)" OFF)
if(GLOSSA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLOSSA_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  target_compile_options(glossa_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(glossa_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The Python module `glossa` (tools/python): required, so that its tests fail rather than skip.
# Not in the sanitizer and fuzz builds: an extension loaded by an uninstrumented interpreter
# needs the ASan runtime preloaded (LD_PRELOAD) and reports the interpreter's own leaks; the
# C++ underneath is the same code those builds check through the program and the unit tests.
option(GLOSSA_PYTHON "Build the Python module glossa (pybind11, Debian's /usr/bin/python3)" ON)
if(GLOSSA_SANITIZE OR GLOSSA_FUZZ)
  set(GLOSSA_PYTHON OFF)
endif()
if(GLOSSA_PYTHON)
  # The static libraries are linked into a shared module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(PNG REQUIRED)  # the figures' embedded images (tools/figures/PngImage)
# The tongue's integrator (IDA), static solver (KINSOL) and their sparse LU (SuiteSparse KLU through
# SUNDIALS' sunlinsol_klu): Debian ships SUNDIALSConfig.cmake; KLU has cmake/FindKLU.cmake.
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
find_package(SUNDIALS 6 REQUIRED COMPONENTS ida kinsol sunlinsolklu sunmatrixsparse nvecserial)
find_package(KLU REQUIRED)

# Where the shared reference data lives (a sibling of the repository, see README).
set(GLOSSA_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "glossa shared/ reference folder")

add_subdirectory(core)
add_subdirectory(acoustics)
add_subdirectory(scores)
add_subdirectory(biomech)
add_subdirectory(synth)
add_subdirectory(tools)
if(GLOSSA_PYTHON)
  add_subdirectory(tools/python)
endif()

if(GLOSSA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GLOSSA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
