# fbvv — verification and validation harness for cohesive CFD-DEM.
cmake_minimum_required(VERSION 3.25)
project(fbvv VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FBVV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FBVV_BUILD_TESTS "Build the GoogleTest unit tests" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial)
find_package(toml11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# `mpirun fbvv validate` shares a tier's runs among the ranks (app/mpi_run_queue.hpp);
# only the fbvv executable links MPI, and it starts MPI only under an MPI launcher.
find_package(MPI REQUIRED COMPONENTS CXX)

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt and friends need not set errno (nothing reads it): the root becomes one instruction
# the force loop can schedule freely. Results are unchanged.
add_compile_options(-fno-math-errno)
if(FBVV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
include(cmake/fuzz.cmake)

# Provenance: the commit and the flags are baked into the binary so every result
# file says which code produced it. The header is regenerated at every build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(FBVV_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
if(FBVV_SANITIZE)
  string(APPEND FBVV_CXX_FLAGS " -fsanitize=address,undefined")
endif()
set(FBVV_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/fbvv/build_info.hpp)
set(_build_info_args
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DTEMPLATE=${CMAKE_SOURCE_DIR}/cmake/build_info.hpp.in
    -DOUTPUT=${FBVV_BUILD_INFO} -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID}
    -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION} "-DFBVV_CXX_FLAGS=${FBVV_CXX_FLAGS}"
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${_build_info_args} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake)
add_custom_target(fbvv_build_info ALL
                  COMMAND ${CMAKE_COMMAND} ${_build_info_args} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
                  BYPRODUCTS ${FBVV_BUILD_INFO}
                  COMMENT "Stamping the build with the current commit")

include(cmake/modules.cmake)

# What every layer shares and nothing of the solver: the error types users see (exit
# codes follow them) and SHA-256.
fbvv_library(common DIR common DEPS OpenSSL::Crypto)

# Statistics of seed ensembles (mean, interval, trend and two-sample tests), on GSL's
# distributions: shared by the gate, the report and the campaign analyses.
fbvv_library(stats DIR stats DEPS fbvv_common GSL::gsl)

# Results schema: read and written by the solver, the report and the gate. It depends
# on nothing of the solver, so a report or a gate can run on anyone's results.
fbvv_library(results DIR results DEPS fbvv_common nlohmann_json::nlohmann_json fmt::fmt)
add_dependencies(fbvv_results fbvv_build_info)

# Hardened TOML loading (size, nesting and number-range limits) for the files users
# write: shared by the case reader and the gate, which link neither each other nor
# the rest of the solver.
fbvv_library(toml_input DIR toml_input DEPS fbvv_common toml11::toml11)

# The solver, one library per module (layering is enforced by the link graph).
fbvv_library(core     DIR solver/core     DEPS fbvv_common Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
# io also compiles the case face of the contact-law units (solver/laws/*.cpp); their
# force-loop face is header-only, inlined by dem.
fbvv_library(io       DIR solver/io solver/laws DEPS fbvv_core fbvv_contact fbvv_results fbvv_toml_input toml11::toml11)
fbvv_library(contact  DIR solver/contact  DEPS fbvv_core)
fbvv_library(dem      DIR solver/dem      DEPS fbvv_core fbvv_contact OpenMP::OpenMP_CXX)
fbvv_library(analysis DIR solver/analysis DEPS fbvv_core fbvv_stats GSL::gsl)
fbvv_library(fluid    DIR solver/fluid    DEPS fbvv_core OpenMP::OpenMP_CXX)
fbvv_library(coupling DIR solver/coupling DEPS fbvv_core fbvv_fluid fbvv_dem OpenMP::OpenMP_CXX)
fbvv_library(sim      DIR solver/sim      DEPS fbvv_io fbvv_dem fbvv_analysis fbvv_coupling fbvv_results)
# The contact-law units (solver/laws/): their case face is compiled with io, their
# force-loop face inlined by dem; this target is both, for their tests.
add_library(fbvv_laws INTERFACE)
target_link_libraries(fbvv_laws INTERFACE fbvv_io fbvv_dem)

# Throughput benchmark cases (fbvv bench).
fbvv_library(bench    DIR bench           DEPS fbvv_sim)
# The coupled bench case reads the kuwagi2000 base case from validation/.
set_source_files_properties(${CMAKE_SOURCE_DIR}/bench/coupled_kuwagi.cpp
                            ${CMAKE_SOURCE_DIR}/bench/bench_cases.cpp
                            PROPERTIES COMPILE_DEFINITIONS FBVV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Report and gate: results files in, figures/pages/verdicts out. No solver link.
fbvv_library(report   DIR reports         DEPS fbvv_results fbvv_stats fbvv_toml_input fmt::fmt toml11::toml11)

# Verification cases self-register; an OBJECT library keeps every registrar linked.
file(GLOB_RECURSE FBVV_VERIFICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/*.cpp)
add_library(fbvv_verification OBJECT ${FBVV_VERIFICATION_SOURCES})
target_link_libraries(fbvv_verification PUBLIC fbvv_sim fbvv_results GSL::gsl SUNDIALS::cvode SUNDIALS::nvecserial)
target_include_directories(fbvv_verification PUBLIC ${CMAKE_SOURCE_DIR})
# The dem-benchmarks case reads its case files from verification/benchmarks/.
set_source_files_properties(${CMAKE_SOURCE_DIR}/verification/cases/dem_benchmarks.cpp
                            PROPERTIES COMPILE_DEFINITIONS FBVV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Validation campaigns: the runner and one analysis per campaign (validation/<name>/),
# registered with FBVV_VALIDATION_CAMPAIGN; an OBJECT library for the same reason.
file(GLOB_RECURSE FBVV_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/validation/*.cpp)
add_library(fbvv_validation OBJECT ${FBVV_VALIDATION_SOURCES})
target_link_libraries(fbvv_validation PUBLIC fbvv_sim fbvv_results fbvv_stats fbvv_analysis GSL::gsl)
target_include_directories(fbvv_validation PUBLIC ${CMAKE_SOURCE_DIR})

file(GLOB FBVV_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(fbvv ${FBVV_APP_SOURCES})
add_dependencies(fbvv fbvv_build_info)
target_link_libraries(fbvv PRIVATE fbvv_verification fbvv_validation fbvv_sim fbvv_bench fbvv_report CLI11::CLI11 fmt::fmt MPI::MPI_CXX)
target_compile_definitions(fbvv PRIVATE FBVV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

enable_testing()
include(cmake/tests.cmake)
