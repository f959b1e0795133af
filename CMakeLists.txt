cmake_minimum_required(VERSION 3.25)
project(gsm VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ccache keyed on paths relative to the source root, so a fresh clone elsewhere still hits.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=true
      ${CCACHE_PROGRAM})
endif()

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED COMPONENTS Core)
find_package(Eigen3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(doctest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_library(TET_LIBRARY tet REQUIRED)
find_path(TET_INCLUDE_DIR tetgen.h REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

add_compile_options(-Wall -Wextra)

# Every directory is one library; sources are globbed so adding a file needs no CMake edit.
function(gsm_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${ARGN})
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

# Exact path: rationals, certified intervals, exact topology.
gsm_library(gsm_reference reference/*.cpp)
target_link_libraries(gsm_reference PUBLIC nlohmann_json::nlohmann_json ${MPFI_LIBRARY} ${MPFR_LIBRARY}
                      ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(gsm_reference PUBLIC CGAL_USE_MPFI)

# Fast double-precision path.
gsm_library(gsm_robust robust/*.cpp robust/fit/*.cpp)
target_link_libraries(gsm_robust PUBLIC gsm_reference)

# Mesh pipeline: validation, TetGen, harmonic function, slices, LSCM (the CGAL-heavy part).
gsm_library(gsm_mesh robust/mesh/*.cpp)
target_include_directories(gsm_mesh PUBLIC ${TET_INCLUDE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(gsm_mesh PUBLIC gsm_robust CGAL::CGAL CGAL::Eigen3_support TBB::tbb ${TET_LIBRARY}
                      ${CHOLMOD_LIBRARY})

file(GLOB cli_sources CONFIGURE_DEPENDS robust/cli/*.cpp)
add_executable(gsm ${cli_sources})
target_link_libraries(gsm PRIVATE gsm_mesh CLI11::CLI11)
target_compile_definitions(gsm PRIVATE GSM_VERSION="${PROJECT_VERSION}")

if(NOT IS_DIRECTORY "${CMAKE_SOURCE_DIR}/../shared")
  message(STATUS "../shared not found: the corpus tests run only the bundled fixtures (fixtures/meshes, fixtures/shapes)")
endif()

# Tests: one executable per oracle_tests/test_*.cpp so a suite compiles and runs on its own.
enable_testing()
include(doctest)
add_library(gsm_doctest_main STATIC oracle_tests/doctest_main.cpp)
target_link_libraries(gsm_doctest_main PUBLIC doctest::doctest)
target_compile_definitions(gsm_doctest_main PUBLIC
  GSM_FIXTURES="${CMAKE_SOURCE_DIR}/fixtures"
  GSM_SHARED="${CMAKE_SOURCE_DIR}/../shared"
  GSM_CLI="$<TARGET_FILE:gsm>")
file(GLOB test_sources CONFIGURE_DEPENDS oracle_tests/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  # doctest_discover_tests splits a test name at ';' into two ctest entries that run nothing and pass.
  file(STRINGS ${source} semicolon_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(semicolon_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name contains ';' (ctest would split it and run nothing): ${semicolon_names}")
  endif()
  add_executable(${name} ${source})
  # Link only what a suite needs, so one half-built module does not hold back the others' tests.
  if(name MATCHES "^test_(mesh|slices)")
    target_link_libraries(${name} PRIVATE gsm_doctest_main gsm_mesh)
  else()
    target_link_libraries(${name} PRIVATE gsm_doctest_main gsm_robust)
  endif()
  if(name MATCHES "^test_(cli|mesh_cli|mesh_corpus)")
    add_dependencies(${name} gsm)
  endif()
  doctest_discover_tests(${name} TEST_PREFIX "${name}:" WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# The sweep (issue 10): per-slice mid-structures matched slice to slice into the GSM; read by `gsm sweep` / `gsm run`.
add_library(gsm_sweep STATIC robust/sweep/slices_dir.cpp robust/sweep/sweep.cpp robust/sweep/gsm_output.cpp
            robust/sweep/surface_distance.cpp)
target_include_directories(gsm_sweep PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gsm_sweep PUBLIC gsm_mesh)
target_link_libraries(gsm PRIVATE gsm_sweep)
foreach(suite IN LISTS test_sources)
  get_filename_component(name ${suite} NAME_WE)
  if(name MATCHES "^test_sweep")
    target_link_libraries(${name} PRIVATE gsm_sweep)
    add_dependencies(${name} gsm)
  endif()
endforeach()
