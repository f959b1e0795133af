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

option(GSM_BUILD_MESH "the mesh pipeline (gsm slices) and its CGAL / TetGen / CHOLMOD / TBB dependencies" ON)
option(GSM_BUILD_TESTS "the doctest suites under oracle_tests/" ON)
option(GSM_WERROR "treat warnings as errors (on in ./scripts/test and CI; off for consumers)" OFF)

find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# CGAL (header-only here): the algebraic kernels of the exact cross-check; the mesh pipeline uses more of it.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED COMPONENTS Core)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
if(GSM_BUILD_MESH)
  find_package(Eigen3 REQUIRED)
  include(CGAL_Eigen3_support)
  find_package(TBB REQUIRED)
  find_library(TET_LIBRARY tet REQUIRED)
  find_path(TET_INCLUDE_DIR tetgen.h REQUIRED)
  find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
endif()

# Warnings are this project's business, not its consumers': flags on the targets below only, never exported.
set(GSM_WARNINGS -Wall -Wextra $<$<BOOL:${GSM_WERROR}>:-Werror>)

# Installed headers keep their folder: consumers write #include "reference/core/curve.hpp".
function(gsm_library name)
  add_library(${name} STATIC ${ARGN})
  string(REPLACE "gsm_" "" module ${name})
  add_library(gsm::${module} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${module})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:include/gsm>)
  target_compile_options(${name} PRIVATE ${GSM_WARNINGS})
endfunction()

# Layers, each linking only the ones below it:
#   core (the vocabulary both paths speak: curves, results, JSON, errors, atomic files; no exact arithmetic)
#   <- reference (the exact path: numbers, certification, input, solvers, topology, checker; GMP/MPFR/MPFI)
#   <- cross_check (a second exact solver on CGAL's algebraic kernels)
#   core <- fit, render, medial (fast path, tracing, mid-structure);  reference + medial <- compose <- CLI;
#   reference + medial + fit <- mesh <- sweep (handed the exact path by the CLI).
gsm_library(gsm_core
  reference/core/curve_eval.cpp
  reference/core/decimal_text.cpp
  reference/core/explain_log.cpp
  reference/core/fast_curve.cpp
  reference/core/json_exact.cpp
  reference/core/medial_result.cpp
  reference/core/output_file.cpp
  reference/core/sha256.cpp)
target_link_libraries(gsm_core PUBLIC nlohmann_json::nlohmann_json OpenSSL::Crypto)

gsm_library(gsm_reference
  reference/numbers/interval.cpp
  reference/numbers/qpoly.cpp
  reference/numbers/rational.cpp
  reference/certification/interval_curve.cpp
  reference/certification/interval_solver.cpp
  reference/certification/maximality.cpp
  reference/input/curve_input.cpp
  reference/input/region_checks.cpp
  reference/input/region_input.cpp
  reference/input/simplicity.cpp
  reference/input/unit_frame.cpp
  reference/solvers/distance_critical.cpp
  reference/solvers/end_points.cpp
  reference/solvers/exact_medial.cpp
  reference/solvers/junctions.cpp
  reference/topology/edge_refinement.cpp
  reference/topology/medial_topology.cpp
  reference/topology/walk_edges.cpp
  reference/checker/checker.cpp)
target_link_libraries(gsm_reference PUBLIC gsm_core ${MPFI_LIBRARY} ${MPFR_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(gsm_reference PUBLIC CGAL_USE_MPFI)
# The double intervals (CGAL::Interval_nt<false>, reference/numbers/interval.hpp) compute under upward rounding
# set once per entry point: -frounding-math stops GCC from folding or moving floating-point operations as if the
# rounding were to nearest. Only the code that computes with them needs it (here, the cross-check through
# CGAL::CGAL, and the tests that do interval arithmetic themselves); the fast path keeps its optimizations.
target_compile_options(gsm_reference PRIVATE -frounding-math)

# The cross-check (gsm medial --cross-check): a second exact solver on CGAL's algebraic kernels, one translation
# unit per kernel (Algebraic_kernel_d_2 alone costs ~25 s and 0.9 GB to compile); its header is free of CGAL.
gsm_library(gsm_cross_check
  reference/cross_check/cross_check.cpp
  reference/cross_check/distance_critical_ak2.cpp
  reference/cross_check/end_points_ak1.cpp)
target_link_libraries(gsm_cross_check PUBLIC gsm_reference PRIVATE CGAL::CGAL)
# GCC 12 reports -Wuse-after-free and -Wmaybe-uninitialized inside CGAL's Handle_with_policy and Curve_analysis_2
# once inlined here (false positives in CGAL 5.5's headers, not in this code).
target_compile_options(gsm_cross_check PRIVATE -Wno-use-after-free -Wno-maybe-uninitialized)

# Fitting shapes and polylines into curves, and rendering: doubles on the vocabulary only.
gsm_library(gsm_fit
  robust/fit/periodic_fit.cpp
  robust/fit/region_fit.cpp
  robust/fit/shape_fit.cpp
  robust/fit/shape_input.cpp)
target_link_libraries(gsm_fit PUBLIC gsm_core)
gsm_library(gsm_render robust/render/render_svg.cpp)
target_link_libraries(gsm_render PUBLIC gsm_core)

# Fast double-precision path, tracing, mid-structure.
gsm_library(gsm_medial
  robust/medial/fast_medial.cpp
  robust/medial/medial_graph.cpp
  robust/medial/medial_seeding.cpp
  robust/medial/medial_trace.cpp
  robust/medial/midstructure.cpp)
target_link_libraries(gsm_medial PUBLIC gsm_core)

# The one place the exact and fast paths meet (an exact result's edges: boundary walk confirmed by tracing): the
# CLI's, a library so the suites comparing the paths link it too.
gsm_library(gsm_compose robust/cli/medial_edges.cpp)
target_link_libraries(gsm_compose PUBLIC gsm_medial gsm_reference)

set(cli_sources
  robust/cli/cmd_bench.cpp
  robust/cli/cmd_check.cpp
  robust/cli/cmd_explain.cpp
  robust/cli/cmd_fit.cpp
  robust/cli/cmd_golden.cpp
  robust/cli/cmd_medial.cpp
  robust/cli/cmd_midstructure.cpp
  robust/cli/cmd_render.cpp
  robust/cli/main.cpp
  robust/cli/output_contract.cpp)

if(GSM_BUILD_MESH)
  # Mesh pipeline: validation, TetGen, harmonic function, slices, LSCM (the CGAL-heavy part).
  gsm_library(gsm_mesh
    robust/mesh/flow.cpp
    robust/mesh/harmonic.cpp
    robust/mesh/level_set.cpp
    robust/mesh/lscm.cpp
    robust/mesh/auto_pins.cpp
    robust/mesh/skeleton.cpp
    robust/mesh/slices.cpp
    robust/mesh/surface_io.cpp
    robust/mesh/tet.cpp
    robust/mesh/topology.cpp)
  target_include_directories(gsm_mesh PUBLIC ${TET_INCLUDE_DIR} ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(gsm_mesh PUBLIC gsm_medial gsm_fit gsm_reference CGAL::CGAL CGAL::Eigen3_support TBB::tbb ${TET_LIBRARY} ${CHOLMOD_LIBRARY})
  # The sweep (issue 10): per-slice mid-structures matched slice to slice into the GSM (gsm sweep, gsm run).
  gsm_library(gsm_sweep
    robust/sweep/gsm_output.cpp
    robust/sweep/png_canvas.cpp
    robust/sweep/slices_dir.cpp
    robust/sweep/surface_distance.cpp
    robust/sweep/sweep.cpp)
  find_package(ZLIB REQUIRED)  # gsm.png
  target_link_libraries(gsm_sweep PUBLIC gsm_mesh PRIVATE ZLIB::ZLIB)
  list(APPEND cli_sources robust/cli/cmd_slices.cpp robust/cli/cmd_sweep.cpp robust/cli/slicing_options.cpp)
endif()

# Commands register themselves, so leaving out the mesh commands' sources leaves them out of the CLI.
add_executable(gsm ${cli_sources})
target_link_libraries(gsm PRIVATE $<$<BOOL:${GSM_BUILD_MESH}>:gsm_sweep> gsm_compose gsm_fit gsm_render gsm_cross_check CLI11::CLI11)
target_compile_definitions(gsm PRIVATE GSM_VERSION="${PROJECT_VERSION}")
target_compile_options(gsm PRIVATE ${GSM_WARNINGS})

# find_package(gsm) for other implementations' test suites: gsm::reference (the exact path and the checker),
# gsm::medial (the fast path and tracing), gsm::fit, gsm::render and gsm::core beneath them, with their headers.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS gsm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS gsm_core gsm_reference gsm_fit gsm_render gsm_medial EXPORT gsmTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY reference robust DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gsm FILES_MATCHING PATTERN "*.hpp"
        PATTERN "cli" EXCLUDE PATTERN "mesh" EXCLUDE PATTERN "sweep" EXCLUDE)
install(EXPORT gsmTargets NAMESPACE gsm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gsm)
configure_package_config_file(cmake/gsmConfig.cmake.in ${CMAKE_BINARY_DIR}/gsmConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gsm)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/gsmConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/gsmConfig.cmake ${CMAKE_BINARY_DIR}/gsmConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gsm)

if(NOT GSM_BUILD_TESTS)
  return()
endif()

if(NOT IS_DIRECTORY "${CMAKE_SOURCE_DIR}/../shared")
  message(STATUS "../shared not found: the corpus tests run only the bundled fixtures (fixtures/meshes, fixtures/shapes)")
endif()

# Tests: one executable per suite so a suite compiles and runs on its own, each linked with the one module it
# needs (so one half-built module does not hold back the others' tests); CLI suites run the built gsm.
enable_testing()
find_package(doctest REQUIRED)
include(doctest)
add_library(gsm_doctest_main STATIC oracle_tests/doctest_main.cpp)
target_link_libraries(gsm_doctest_main PUBLIC doctest::doctest)
target_compile_definitions(gsm_doctest_main PUBLIC
  GSM_FIXTURES="${CMAKE_SOURCE_DIR}/fixtures"
  GSM_SHARED="${CMAKE_SOURCE_DIR}/../shared"
  GSM_CLI="$<TARGET_FILE:gsm>")

function(gsm_test name module)
  set(source oracle_tests/${name}.cpp)
  # doctest_discover_tests splits a test name at ';' into two ctest entries that run nothing and pass.
  file(STRINGS ${source} semicolon_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(semicolon_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name contains ';' (ctest would split it and run nothing): ${semicolon_names}")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gsm_doctest_main ${module})
  target_compile_options(${name} PRIVATE ${GSM_WARNINGS})
  if(ARGN STREQUAL "CLI")
    add_dependencies(${name} gsm)
  endif()
  doctest_discover_tests(${name} TEST_PREFIX "${name}:" WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endfunction()

gsm_test(test_reference_cross_check gsm_cross_check CLI)
gsm_test(test_reference_univariate gsm_reference)
gsm_test(test_reference_vocabulary gsm_reference)
gsm_test(test_reference_explain gsm_reference)
gsm_test(test_reference_interval gsm_reference)
gsm_test(test_reference_medial "gsm_medial;gsm_reference")
gsm_test(test_reference_oracle gsm_reference)
gsm_test(test_reference_region gsm_reference CLI)
gsm_test(test_reference_region_medial gsm_reference)
gsm_test(test_reference_simplicity gsm_reference)
gsm_test(test_reference_subdivision gsm_reference)
gsm_test(test_reference_unit_frame gsm_reference)
# The suites that run interval arithmetic themselves (under UpwardRounding, as the solvers do).
target_compile_options(test_reference_interval PRIVATE -frounding-math)
target_compile_options(test_reference_medial PRIVATE -frounding-math)
target_compile_options(test_reference_subdivision PRIVATE -frounding-math)
gsm_test(test_core_curve_eval gsm_reference)
gsm_test(test_medial_fast "gsm_medial;gsm_reference")
gsm_test(test_fit_periodic gsm_fit)
gsm_test(test_fit_needles gsm_fit CLI)
gsm_test(test_fit_region gsm_fit CLI)
gsm_test(test_medial_graph gsm_compose)
gsm_test(test_trace_region "gsm_compose;gsm_fit" CLI)
gsm_test(test_medial_midstructure gsm_medial)
gsm_test(test_oracle_corpus gsm_compose)
gsm_test(test_oracle_metamorphic "gsm_medial;gsm_reference")
gsm_test(test_oracle_random "gsm_medial;gsm_reference")
gsm_test(test_oracle_similarity "gsm_medial;gsm_reference")
gsm_test(test_oracle_mpeg7 "gsm_medial;gsm_fit;gsm_reference")
gsm_test(test_oracle_region_fast "gsm_medial;gsm_reference" CLI)

# Corpus suites: one test per data item, listed here at configure time (a changed list file or folder reconfigures)
# into BUILD/cases/SUITE.cases, which the suite includes (oracle_tests/corpus_cases.hpp).
function(gsm_cases suite why_none)
  set(lines "")
  foreach(name ${ARGN})
    string(APPEND lines "GSM_CASE(\"${name}\")\n")
  endforeach()
  if(lines STREQUAL "")
    set(lines "GSM_NO_CASES(\"${why_none}\")\n")
  endif()
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/cases/${suite}.cases CONTENT "${lines}" @ONLY)
  target_include_directories(${suite} PRIVATE ${CMAKE_BINARY_DIR}/cases)
endfunction()

set(GSM_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fixtures/curves/corpus.txt)
file(READ ${CMAKE_SOURCE_DIR}/fixtures/curves/corpus.txt corpus_text)
# Names only (the rest of a line may hold ';', which CMake would split): a name starts a non-comment line.
string(REGEX MATCHALL "(^|\n)[A-Za-z0-9][A-Za-z0-9._-]*" corpus_matches "${corpus_text}")
set(corpus_names "")
set(similarity_names "")
foreach(match ${corpus_matches})
  string(STRIP "${match}" name)
  list(APPEND corpus_names "${name}")
  list(APPEND similarity_names "exact path similarity: ${name}")
endforeach()
foreach(name ${corpus_names})
  list(APPEND similarity_names "fast path similarity: ${name}")
endforeach()
gsm_cases(test_oracle_corpus "fixtures/curves/corpus.txt is missing or empty: no corpus case ran" ${corpus_names})
gsm_cases(test_oracle_similarity "fixtures/curves/corpus.txt is missing or empty: no similarity case ran"
          ${similarity_names})

file(GLOB bundled_shapes CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fixtures/shapes/mpeg7/*.ctx)
file(GLOB shared_shapes CONFIGURE_DEPENDS ${GSM_SHARED_DIR}/shapes/mpeg7/*.ctx)
set(shape_names "")
foreach(file ${bundled_shapes})
  get_filename_component(stem ${file} NAME_WLE)
  list(APPEND shape_names "bundled ${stem}")
endforeach()
foreach(file ${shared_shapes})
  get_filename_component(stem ${file} NAME_WLE)
  list(APPEND shape_names "shared ${stem}")
endforeach()
if(bundled_shapes)
  list(PREPEND shape_names "shared corpus present")
endif()
gsm_cases(test_oracle_mpeg7 "no .ctx shape found in fixtures/shapes/mpeg7" ${shape_names})
gsm_test(test_cli_check gsm_core CLI)
gsm_test(test_cli_contract gsm_core CLI)
gsm_test(test_cli_debugger gsm_core CLI)
gsm_test(test_cli_medial gsm_reference CLI)
if(GSM_BUILD_MESH)
  gsm_test(test_mesh_cli gsm_mesh CLI)
  gsm_test(test_mesh_corpus gsm_mesh CLI)
  gsm_test(test_mesh_flow gsm_mesh)
  gsm_test(test_mesh_reeb gsm_mesh)
  gsm_test(test_mesh_slices gsm_mesh)
  gsm_test(test_mesh_validate gsm_mesh)
  gsm_test(test_sweep_cli gsm_sweep CLI)
  target_link_libraries(test_sweep_cli PRIVATE ZLIB::ZLIB)  # reads gsm.png back
  gsm_test(test_sweep_gsm gsm_sweep CLI)
  gsm_test(test_sweep_kitten gsm_sweep CLI)

  # Every bundled mesh, then the shared meshes not bundled (by file name).
  file(GLOB bundled_meshes CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fixtures/meshes/*.off)
  file(GLOB shared_meshes CONFIGURE_DEPENDS ${GSM_SHARED_DIR}/meshes/*.off ${GSM_SHARED_DIR}/meshes/*.mesh)
  set(mesh_names "")
  set(bundled_files "")
  foreach(file ${bundled_meshes})
    get_filename_component(name ${file} NAME)
    list(APPEND bundled_files ${name})
    list(APPEND mesh_names "bundled ${name}")
  endforeach()
  foreach(file ${shared_meshes})
    get_filename_component(name ${file} NAME)
    if(NOT name IN_LIST bundled_files)
      list(APPEND mesh_names "shared ${name}")
    endif()
  endforeach()
  if(bundled_meshes)
    list(PREPEND mesh_names "shared corpus present")
  endif()
  gsm_cases(test_mesh_corpus "no .off mesh found in fixtures/meshes" ${mesh_names})
  # The sweep's corpus: the same meshes, Medit tet meshes left out (gsm run starts from a surface).
  set(sweep_names "")
  foreach(name ${mesh_names})
    if(name STREQUAL "shared corpus present")
      list(APPEND sweep_names "${name}")
    elseif(NOT name MATCHES "\\.mesh$")
      string(REGEX REPLACE "^(bundled|shared) " "gsm \\1 " sweep_name "${name}")
      list(APPEND sweep_names "${sweep_name}")
    endif()
  endforeach()
  gsm_cases(test_sweep_gsm "no .off mesh found in fixtures/meshes" ${sweep_names})
endif()

# The installed package as another project uses it: install into a scratch prefix, build a consumer that checks
# a candidate through gsm::reference, run it.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DSCRATCH=${CMAKE_BINARY_DIR}/install_consumer -P ${CMAKE_SOURCE_DIR}/oracle_tests/install_consumer/run.cmake)
