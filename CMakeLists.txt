cmake_minimum_required(VERSION 3.22)
project(kolsky VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 without -ffast-math: results must be bit-for-bit reproducible and NaN checks must work.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=x86-64-v2 -DNDEBUG")
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)

# The git revision goes into every output file's /meta.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE KOLSKY_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT KOLSKY_GIT_REVISION)
  set(KOLSKY_GIT_REVISION "unknown")
endif()

add_subdirectory(lib)
add_subdirectory(compression)
add_subdirectory(shpb)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
