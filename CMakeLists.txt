cmake_minimum_required(VERSION 3.18)
project(mpsflume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Nothing reads errno after a math call or traps on a floating-point exception. Without
# -fno-math-errno every sqrt in the pair loops carries a branch to the library call that
# would set errno; without -fno-trapping-math the compiler keeps the weight's select at the
# kernel radius as a branch, and the weight loops cannot be vectorised. Neither flag
# changes a value (sqrt and division are correctly rounded in vector registers too), and
# no floating-point reordering is allowed.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno> $<$<COMPILE_LANGUAGE:CXX>:-fno-trapping-math>)

option(MPSFLUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MPSFLUME_WERROR "Treat warnings as errors" OFF)
# clang-tidy on every source of the core library as it compiles (.clang-tidy holds the
# checks); off by default, since it doubles the build time.
option(MPSFLUME_CLANG_TIDY "Run clang-tidy (.clang-tidy) on src/ while compiling" OFF)
# The fuzz test's number of mutated case files; the sanitizer build runs fewer (each run is
# several times slower there).
set(MPSFLUME_FUZZ_COUNT 200 CACHE STRING "Mutated case files run by the fuzz test")
# A fixed seed keeps CI reproducible; configure with another (or run the script without
# --seed, which takes the clock) to explore new mutations.
set(MPSFLUME_FUZZ_SEED 20261213 CACHE STRING "Seed of the fuzz test's mutations")

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
# The error handler re-reads a case file PETSc rejected, to name it (PETSc links libyaml too).
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(nlohmann_json 3 REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
# The Poisson matrix is built in hypre's ParCSR format directly (solver/ppe_matrix.cpp),
# through hypre's own headers; libhypre-dev comes with petsc-dev.
find_path(HYPRE_INCLUDE_DIR _hypre_parcsr_mv.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)

file(GLOB_RECURSE MPSFLUME_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER MPSFLUME_SOURCES EXCLUDE REGEX ".*/src/main\\.cpp$")

add_library(mpsflume_core STATIC ${MPSFLUME_SOURCES})
if(MPSFLUME_CLANG_TIDY)
  find_program(CLANG_TIDY_EXE NAMES clang-tidy clang-tidy-14 REQUIRED)
  set_target_properties(mpsflume_core PROPERTIES CXX_CLANG_TIDY "${CLANG_TIDY_EXE}")
endif()
target_include_directories(mpsflume_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${METIS_INCLUDE_DIR})
target_include_directories(mpsflume_core SYSTEM PUBLIC ${HYPRE_INCLUDE_DIR})
target_link_libraries(mpsflume_core PUBLIC MPI::MPI_CXX PkgConfig::PETSC PkgConfig::HDF5MPI
                      PkgConfig::GSL nlohmann_json::nlohmann_json ${METIS_LIBRARY} ${HYPRE_LIBRARY})
target_link_libraries(mpsflume_core PRIVATE PkgConfig::YAML)
target_compile_options(mpsflume_core PUBLIC -Wall -Wextra)
target_compile_definitions(mpsflume_core PUBLIC MPSFLUME_VERSION="${PROJECT_VERSION}")
if(MPSFLUME_WERROR)
  target_compile_options(mpsflume_core PUBLIC -Werror)
endif()
# Any undefined behaviour stops the program (no recovery), so that a test run under the
# sanitizers fails on it instead of printing a line nobody reads.
if(MPSFLUME_SANITIZE)
  target_compile_options(mpsflume_core PUBLIC -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(mpsflume_core PUBLIC -fsanitize=address,undefined)
endif()

# `cmake --build build --target format` applies .clang-format to src/ and tests/ C++.
find_program(CLANG_FORMAT_EXE NAMES clang-format clang-format-14)
if(CLANG_FORMAT_EXE)
  file(GLOB_RECURSE MPSFLUME_FORMATTED CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/src/*.hpp
       ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.hpp)
  add_custom_target(format COMMAND ${CLANG_FORMAT_EXE} -i ${MPSFLUME_FORMATTED} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                    COMMENT "clang-format -i on src/ and tests/")
endif()

add_executable(mpsflume src/main.cpp)
target_link_libraries(mpsflume PRIVATE mpsflume_core)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
