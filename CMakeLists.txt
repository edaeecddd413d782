cmake_minimum_required(VERSION 3.24)  # 3.24: $<LINK_LIBRARY:WHOLE_ARCHIVE> for the loadings
project(kolsky VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 without -ffast-math: results must be bit-for-bit reproducible and NaN checks must work.
# The instruction set: "auto" takes the widest of x86-64-v4 (AVX-512), x86-64-v3 (AVX2 with fused
# multiply-add) and x86-64-v2 that the compiler has and this machine runs. FMA rounds a*b+c once, so
# results differ in the last bits between v2 and the others; v4 widens the SIMD lanes from 4 doubles
# to 8, each lane doing the same operations, and gives the same results as v3 to the bit on the
# cases compared (docs/performance.md). Set KOLSKY_ARCH=x86-64-v2 to match runs from older machines
# bit for bit. Every output's /meta records the choice.
set(KOLSKY_ARCH "auto" CACHE STRING "instruction set to build for: auto, x86-64-v2, x86-64-v3, x86-64-v4, native, ...")
set(KOLSKY_INSTRUCTION_SET "${KOLSKY_ARCH}")
if(KOLSKY_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v4")
  check_cxx_source_runs([=[
    #include <immintrin.h>
    int main() {
      volatile double a = 1.5, b = 2.0, c = 0.25;
      __m512d v = _mm512_fmadd_pd(_mm512_set1_pd(a), _mm512_set1_pd(b), _mm512_set1_pd(c));
      __mmask8 m = _mm512_cmp_pd_mask(v, _mm512_set1_pd(3.25), _CMP_EQ_OQ);
      return m == 0xff ? 0 : 1;
    }]=] KOLSKY_RUNS_X86_64_V4)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs([=[
    #include <immintrin.h>
    int main() {
      volatile double a = 1.5, b = 2.0, c = 0.25;
      __m256d v = _mm256_fmadd_pd(_mm256_set1_pd(a), _mm256_set1_pd(b), _mm256_set1_pd(c));
      return _mm256_cvtsd_f64(v) == 3.25 ? 0 : 1;
    }]=] KOLSKY_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(KOLSKY_RUNS_X86_64_V4)
    set(KOLSKY_INSTRUCTION_SET "x86-64-v4")
  elseif(KOLSKY_RUNS_X86_64_V3)
    set(KOLSKY_INSTRUCTION_SET "x86-64-v3")
  else()
    set(KOLSKY_INSTRUCTION_SET "x86-64-v2")
  endif()
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=${KOLSKY_INSTRUCTION_SET} -DNDEBUG")
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")  # -march is a Release flag; say what the build really is
  set(KOLSKY_INSTRUCTION_SET "compiler default (${CMAKE_BUILD_TYPE} build)")
endif()
message(STATUS "kolsky: instruction set ${KOLSKY_INSTRUCTION_SET}")
add_compile_options(-Wall -Wextra)
# GCC 12's AVX-512 square root starts from _mm512_undefined_pd, which -Wmaybe-uninitialized reports
# wherever std::experimental::simd inlines it (GCC bug 105593, fixed in GCC 13).
if(KOLSKY_INSTRUCTION_SET MATCHES "v4|native" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-maybe-uninitialized)
endif()
# AddressSanitizer and UndefinedBehaviorSanitizer on everything (the program, the tests, the fuzz
# targets): tests/sanitize.sh builds this way into build-sanitize and runs the fast tests. Any
# finding ends the test that made it (no recovery), so the label is clean or red.
option(KOLSKY_SANITIZE "build with -fsanitize=address,undefined" OFF)
# libFuzzer targets (clang): everything instrumented for coverage, with both sanitizers.
option(KOLSKY_FUZZ "build tests/fuzz as libFuzzer programs (clang)" OFF)
if(KOLSKY_FUZZ)
  set(KOLSKY_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(KOLSKY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Position-independent code everywhere, so that the same libraries link into the program and into
# the Python package's module; without semantic interposition calls between the libraries' functions
# are bound and inlined as in a program.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
# Changes no value: std::sqrt need not set errno (no argument is negative), so it is one instruction
# instead of one with a branch to the library for negative arguments.
add_compile_options(-fno-math-errno)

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
# The loadings. Each is a folder with a library kolsky_<folder> that registers itself with the run
# layer (lib/run/loading_registry.hpp); it is linked whole, so that its registration is kept even
# though nothing calls it by name. A new loading is its folder and its name in this list.
set(KOLSKY_LOADINGS compression shpb bending spall)
add_library(kolsky_loadings INTERFACE)
foreach(loading IN LISTS KOLSKY_LOADINGS)
  add_subdirectory(${loading})
  target_link_libraries(kolsky_loadings INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,kolsky_${loading}>")
endforeach()
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(python)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
