cmake_minimum_required(VERSION 3.25)
project(tdem VERSION 0.1.0 DESCRIPTION "Thermal discrete element method" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TDEM_BUILD_TESTS "Build the test suite" ON)
option(TDEM_BUILD_BENCH "Build the Google Benchmark kernels" ON)
# The SIMD target, as GROMACS's GMX_SIMD: `native` tunes for the build machine (-march=native;
# the contact pass's AVX-512 loop where the compiler then defines __AVX512F__), `avx512` and
# `avx2` for a known instruction set (x86-64-v4, with the AVX-512 loop, and x86-64-v3), `none`
# for no -march at all (the plain loop only, for packagers). Every target runs the same contact
# law source; the results are the same bit for bit.
set(TDEM_SIMD native CACHE STRING "SIMD target: native, avx512, avx2 or none")
set_property(CACHE TDEM_SIMD PROPERTY STRINGS native avx512 avx2 none)
if(DEFINED TDEM_NATIVE)
    message(DEPRECATION "TDEM_NATIVE is replaced by TDEM_SIMD (TDEM_NATIVE=OFF is TDEM_SIMD=none)")
    if(NOT TDEM_NATIVE)
        set_property(CACHE TDEM_SIMD PROPERTY VALUE none)
    endif()
    unset(TDEM_NATIVE CACHE)
endif()
option(TDEM_FUZZ "Build only the libFuzzer targets of the readers (clang; see fuzz/)" OFF)
# MPI domain decomposition (src/tdem/parallel/): on where an MPI is found (scripts/install-deps
# installs Debian's Open MPI). OFF builds the serial library, whose parallel/ code then runs as
# one rank (parallel/Communicator), so both builds compile the same sources.
if(NOT DEFINED TDEM_MPI OR TDEM_MPI)
    find_package(MPI COMPONENTS CXX QUIET)
endif()
option(TDEM_MPI "Build with MPI: tdem run under mpirun decomposes the bed over the ranks"
       ${MPI_CXX_FOUND})
if(TDEM_MPI AND NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "TDEM_MPI is ON but no MPI was found: install libopenmpi-dev "
                        "(scripts/install-deps) or configure with -DTDEM_MPI=OFF")
endif()
# hypre, the distributed solver of the static heat stage's steady and implicit solves under MPI
# (parallel/HypreSolve): needed by an MPI build only; the serial build solves with Eigen alone.
if(TDEM_MPI)
    list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
    find_package(HYPRE)
    if(NOT HYPRE_FOUND)
        message(FATAL_ERROR "TDEM_MPI is ON but hypre was not found: install libhypre-dev "
                            "(scripts/install-deps) or configure with -DTDEM_MPI=OFF")
    endif()
endif()

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
# The lane type of the AVX-512 pair loop (core/SimdDoubles.hpp): xsimd, header only. Builds for
# `avx2` or `none` never include it; `native` does where the machine has AVX-512.
# (Its CMake package is not used: Debian's names xtl as a link dependency that is not installed.)
include(CheckIncludeFileCXX)
check_include_file_cxx(xsimd/xsimd.hpp TDEM_HAVE_XSIMD)
if(NOT TDEM_HAVE_XSIMD AND TDEM_SIMD MATCHES "^(native|avx512)$")
    message(FATAL_ERROR "TDEM_SIMD=${TDEM_SIMD} needs xsimd for the AVX-512 pair loop: install it "
                        "(Debian: libxsimd-dev; scripts/install-deps) or configure with "
                        "-DTDEM_SIMD=avx2 or none")
endif()

add_library(tdem_warnings INTERFACE)
target_compile_options(tdem_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wno-sign-conversion)
if(TDEM_SIMD STREQUAL "native")
    add_compile_options(-march=native)
elseif(TDEM_SIMD STREQUAL "avx512")
    add_compile_options(-march=x86-64-v4)
elseif(TDEM_SIMD STREQUAL "avx2")
    add_compile_options(-march=x86-64-v3)
elseif(NOT TDEM_SIMD STREQUAL "none")
    message(FATAL_ERROR "TDEM_SIMD must be native, avx512, avx2 or none, not '${TDEM_SIMD}'")
endif()
# Every multiply and add rounded on its own (no fused multiply-add contraction): the contact
# loop is vectorised, and a contracted loop body and its scalar remainder would round one pair
# differently depending on where a thread's share of the entries begins, so results would
# depend on the thread count.
add_compile_options(-ffp-contract=off)

# A fuzz build is its own configuration (preset `fuzz`, scripts/fuzz): the readers' sources
# instrumented for libFuzzer, nothing else.
if(TDEM_FUZZ)
    add_subdirectory(fuzz)
    return()
endif()

# Sources are found by folder so that adding a file needs no edit here; the folders are the
# architecture (see ARCHITECTURE.md).
file(GLOB_RECURSE TDEM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tdem/*.cpp)

# How every library source is compiled; the test of the law registry compiles some sources a
# second time the same way (tests/CMakeLists.txt).
function(tdem_library_settings target)
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} PUBLIC OpenMP::OpenMP_CXX fmt::fmt Eigen3::Eigen
                          PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                                  tdem_warnings)
    # No errno from sqrt and friends: the library never reads errno after maths (only after
    # system calls), and without the flag every std::sqrt carries a compare and a call for
    # negative input. Results for finite, in-domain inputs are unchanged (same instruction,
    # same rounding).
    target_compile_options(${target} PRIVATE -fno-math-errno)
    target_compile_definitions(${target} PUBLIC TDEM_VERSION="${PROJECT_VERSION}"
                                                TDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(TDEM_MPI)
        target_link_libraries(${target} PUBLIC MPI::MPI_CXX PRIVATE HYPRE::HYPRE)
        target_compile_definitions(${target} PUBLIC TDEM_MPI)
    endif()
endfunction()

# The sources that include the conductance-law registry, and the rest (compiled once, shared
# with the registry's test, which builds the former again with an extra law).
include(cmake/IncludersOf.cmake)
tdem_includers_of(TDEM_LAW_SOURCES ${PROJECT_SOURCE_DIR}/src tdem/thermal/ConductanceLaw.hpp)
set(TDEM_LAW_FREE_SOURCES ${TDEM_SOURCES})
list(REMOVE_ITEM TDEM_LAW_FREE_SOURCES ${TDEM_LAW_SOURCES})
add_library(tdem_law_free OBJECT ${TDEM_LAW_FREE_SOURCES})
tdem_library_settings(tdem_law_free)
add_library(tdem_lib ${TDEM_LAW_SOURCES} $<TARGET_OBJECTS:tdem_law_free>)
add_library(tdem::lib ALIAS tdem_lib)
tdem_library_settings(tdem_lib)

# The Python module (python/, docs/python.md): pybind11 against Debian's /usr/bin/python3, whose
# numpy and pytest the module and its tests use (another python3 first on PATH cannot see them).
# On when both are found, so a build without them still works. The extension links the library
# statically, so the library is position independent then; -fno-semantic-interposition keeps
# GCC inlining its functions across files as in a plain executable.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development QUIET)
if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
endif()
set(tdem_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
    set(tdem_python_default ON)
endif()
option(TDEM_PYTHON "Build the Python module (needs pybind11 and Python 3 with numpy)"
       ${tdem_python_default})
if(TDEM_PYTHON)
    set_target_properties(tdem_law_free tdem_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(tdem_law_free PRIVATE -fno-semantic-interposition)
    target_compile_options(tdem_lib PRIVATE -fno-semantic-interposition)
endif()

add_executable(tdem ${PROJECT_SOURCE_DIR}/apps/tdem/main.cpp)
target_link_libraries(tdem PRIVATE tdem::lib CLI11::CLI11 tdem_warnings)

# `cmake --install build/release --prefix PREFIX`: PREFIX/bin/tdem finds its plot script and
# cases in PREFIX/share/tdem/ (workflow/DataFiles.cpp: the path from the binary's folder).
include(GNUInstallDirs)
file(RELATIVE_PATH data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/tdem)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/tdem/workflow/DataFiles.cpp PROPERTIES
                            COMPILE_DEFINITIONS TDEM_DATA_FROM_BIN="${data_from_bin}")
install(TARGETS tdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tdem)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tdem/cases)

if(TDEM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(TDEM_PYTHON)
    add_subdirectory(python)
endif()
if(TDEM_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
