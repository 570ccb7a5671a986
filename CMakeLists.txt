# PDDL+ planner and validator. Layering: parser <- core <- {planner, validator};
# each folder is a library target so that a layering mistake fails at link time.
cmake_minimum_required(VERSION 3.25)
project(pddlplus VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PDDLPLUS_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(PDDLPLUS_TESTS "Build the tests" ON)
option(PDDLPLUS_FUZZ "Build the libFuzzer target (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(PDDLPLUS_WERROR)
  add_compile_options(-Werror)
endif()

find_package(BISON 3.8 REQUIRED)
find_package(FLEX 2.6 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)
# xxHash is used header-only (XXH_INLINE_ALL) for the planner's state hashing.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
# MPI is optional: with it, planner-mpi shares A* out over processes
# (planner/search/mpi/); without it, planner-mpi only says that it is missing.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  message(STATUS "MPI ${MPI_CXX_VERSION} found: building planner-mpi")
else()
  message(STATUS "MPI not found: planner-mpi will only say so (apt-get install libopenmpi-dev openmpi-bin)")
endif()

add_subdirectory(parser)
add_subdirectory(core)
add_subdirectory(domains)
add_subdirectory(planner)
add_subdirectory(validator)
# The libFuzzer targets (parser, plan reader, replay) sit on top of the rest.
if(PDDLPLUS_FUZZ)
  add_subdirectory(fuzz)
endif()

if(PDDLPLUS_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
