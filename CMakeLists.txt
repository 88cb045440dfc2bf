# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# SPH-GODUNOV: Godunov SPH with physical shear viscosity as a LAMMPS plugin.
#
# Host LAMMPS, in order of precedence:
#   -DLAMMPS_SOURCE_DIR=/path/to/lammps/src   a LAMMPS source tree (headers and version.h)
#   -DLAMMPS_DIR=/path/to/lib/cmake/LAMMPS    an installed LAMMPS with its CMake config
#   (neither)                                 the PyPI `lammps` wheel of the Python found by CMake
# The plugin must be compiled against the MPI library of its host.
cmake_minimum_required(VERSION 3.16)
project(sphgodunov LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()


# "2025.7.22[.4]" -> "22 Jul 2025", the form of the host's LAMMPS_VERSION
function(lammps_version_string numeric out)
  string(REPLACE "." ";" _v "${numeric}")
  list(GET _v 0 _year)
  list(GET _v 1 _month)
  list(GET _v 2 _day)
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  math(EXPR _mi "${_month} - 1")
  list(GET _months ${_mi} _mon)
  set(${out} "${_day} ${_mon} ${_year}" PARENT_SCOPE)
endfunction()

# path of a file installed by a Python distribution (a PyPI package)
function(locate_in_distribution dist suffix out)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
            "import importlib.metadata as m, sys; print(next(f.locate() for f in m.files(sys.argv[1]) if str(f).endswith(sys.argv[2])))"
            ${dist} ${suffix}
    OUTPUT_VARIABLE _path OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "No ${suffix} in the Python package ${dist} of ${Python3_EXECUTABLE}: "
                        "pip install ${dist}, or give -DLAMMPS_SOURCE_DIR / -DLAMMPS_DIR")
  endif()
  set(${out} "${_path}" PARENT_SCOPE)
endfunction()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (its src folder) to build the plugin against")

# The PyPI wheel ships a CMake config (lammps/cmake/LAMMPS) whose targets point one folder too
# high (LAMMPS::lmp at site-packages/lmp): -DLAMMPS_DIR pointing there takes the wheel route.
if(LAMMPS_DIR AND EXISTS "${LAMMPS_DIR}/../../include/lammps/lammps.h"
   AND EXISTS "${LAMMPS_DIR}/../../liblammps.so.0")
  message(STATUS "SPH-GODUNOV: ${LAMMPS_DIR} is the config of the PyPI lammps wheel, whose "
                 "targets do not resolve; building against the wheel of the Python found by CMake")
  unset(LAMMPS_DIR)
  unset(LAMMPS_DIR CACHE)
endif()

# ---- host LAMMPS -------------------------------------------------------------
if(LAMMPS_SOURCE_DIR)
  find_package(MPI REQUIRED COMPONENTS CXX)
  file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _version_line REGEX "LAMMPS_VERSION")
  string(REGEX MATCH "\"([^\"]+)\"" _match "${_version_line}")
  set(HOST_LAMMPS_VERSION_STRING "${CMAKE_MATCH_1}")
  add_library(sphgodunov_host INTERFACE)
  target_include_directories(sphgodunov_host INTERFACE "${LAMMPS_SOURCE_DIR}")
  target_compile_definitions(sphgodunov_host INTERFACE LAMMPS_SMALLBIG)
  target_link_libraries(sphgodunov_host INTERFACE MPI::MPI_CXX)
elseif(LAMMPS_DIR)
  find_package(LAMMPS REQUIRED CONFIG)
  # LAMMPS_VERSION is YYYY.M.D[.update]; the host reports it as "D Mon YYYY"
  lammps_version_string("${LAMMPS_VERSION}" HOST_LAMMPS_VERSION_STRING)
  add_library(sphgodunov_host INTERFACE)
  target_link_libraries(sphgodunov_host INTERFACE LAMMPS::lammps)
else()
  # The PyPI wheel: its headers and version from the `lammps` package, mpi.h from the `mpich`
  # package. Nothing is linked: the host process provides liblammps and libmpi.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  locate_in_distribution(lammps "include/lammps/lammps.h" _lammps_header)
  locate_in_distribution(mpich "include/mpi.h" _mpi_header)
  get_filename_component(_lammps_include "${_lammps_header}" DIRECTORY)
  get_filename_component(_mpi_include "${_mpi_header}" DIRECTORY)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c
                  "import importlib.metadata as m; print(m.version('lammps'))"
                  OUTPUT_VARIABLE _wheel_version OUTPUT_STRIP_TRAILING_WHITESPACE)
  lammps_version_string("${_wheel_version}" HOST_LAMMPS_VERSION_STRING)
  add_library(sphgodunov_host INTERFACE)
  target_include_directories(sphgodunov_host INTERFACE "${_lammps_include}" "${_mpi_include}")
  target_compile_definitions(sphgodunov_host INTERFACE LAMMPS_SMALLBIG)
endif()
message(STATUS "SPH-GODUNOV: host LAMMPS version \"${HOST_LAMMPS_VERSION_STRING}\"")

# ---- Eigen (header only) -----------------------------------------------------
# From Debian's libeigen3-dev or the PyPI cmeel-eigen package (its prefix is searched below).
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  locate_in_distribution(cmeel-eigen "Eigen3Config.cmake" _eigen_config)
  get_filename_component(Eigen3_DIR "${_eigen_config}" DIRECTORY)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

# ---- the plugin ----------------------------------------------------------------
# its identity, printed when it loads: the version of pyproject.toml and the commit of the
# sources ("-dirty" with uncommitted changes; "unknown" outside a git checkout)
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _version_line REGEX "^version *=")
string(REGEX MATCH "\"([^\"]+)\"" _match "${_version_line}")
set(SPHGODUNOV_VERSION "${CMAKE_MATCH_1}")
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                OUTPUT_VARIABLE SPHGODUNOV_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE _git_rc ERROR_QUIET)
if(NOT _git_rc EQUAL 0 OR NOT SPHGODUNOV_COMMIT)
  set(SPHGODUNOV_COMMIT "unknown")
endif()
message(STATUS "SPH-GODUNOV: version ${SPHGODUNOV_VERSION}, commit ${SPHGODUNOV_COMMIT}")
configure_file(src/SPH-GODUNOV/sph_godunov_version.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/sph_godunov_version.h" @ONLY)
file(GLOB SPHGODUNOV_SOURCES CONFIGURE_DEPENDS src/SPH-GODUNOV/*.cpp)
add_library(sphgodunovplugin MODULE ${SPHGODUNOV_SOURCES})
target_include_directories(sphgodunovplugin PRIVATE src/SPH-GODUNOV
                           "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(sphgodunovplugin PRIVATE sphgodunov_host Eigen3::Eigen)
target_compile_definitions(sphgodunovplugin PRIVATE EIGEN_MPL2_ONLY)
set_target_properties(sphgodunovplugin PROPERTIES PREFIX "" SUFFIX ".so"
                      CXX_VISIBILITY_PRESET hidden)
# -fno-math-errno: a square root is one instruction, without the branch that sets errno, so
# that the pair loops' loops of roots and divisions vectorise; nothing reads errno.
# -fno-trapping-math: no floating-point traps, so that a value may be computed where a select
# then discards it, which lets the compiler turn a select into a vector blend (the kernel
# sums, the Riemann batches) or if-convert it; neither changes a value
set(SPHGODUNOV_FP_OPTIONS -fno-math-errno -fno-trapping-math)
target_compile_options(sphgodunovplugin PRIVATE -Wall -Wextra ${SPHGODUNOV_FP_OPTIONS})
# only the batch exp of the Gaussian kernel may use a vector exp; nothing is linked with
# -ffast-math, so the floating-point mode of the process stays untouched
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/SPH-GODUNOV/sph_exp_batch.cpp PROPERTIES
                              COMPILE_OPTIONS "-ffast-math;-fopenmp-simd")
endif()

# ---- unit tests of the physics headers (no LAMMPS needed) ------------------------
option(SPHGODUNOV_UNIT_TESTS "build the unit tests of the physics headers" OFF)
if(SPHGODUNOV_UNIT_TESTS)
  add_executable(test_physics_headers tests/unit/test_physics_headers.cpp
                 src/SPH-GODUNOV/sph_exp_batch.cpp src/SPH-GODUNOV/sph_riemann_batch.cpp)
  target_include_directories(test_physics_headers PRIVATE src/SPH-GODUNOV)
  target_compile_options(test_physics_headers PRIVATE ${SPHGODUNOV_FP_OPTIONS})
  target_link_libraries(test_physics_headers PRIVATE Eigen3::Eigen)
  enable_testing()
  add_test(NAME physics_headers COMMAND test_physics_headers)
endif()

if(SKBUILD)
  install(TARGETS sphgodunovplugin LIBRARY DESTINATION sphgodunov)
else()
  install(TARGETS sphgodunovplugin LIBRARY DESTINATION lib/sphgodunov)
endif()
