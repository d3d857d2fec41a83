cmake_minimum_required(VERSION 3.18)
project(hoistdyn VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HD_WERROR "Treat compiler warnings as errors" OFF)
option(HD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HD_WITH_MPI "hoistdyn sweep spreads its runs over MPI ranks under mpirun (Open MPI)" OFF)
# The time step is a few small dense kernels: the vector width of the build machine makes it
# about twice as fast. Turn off for a binary that must run on older processors.
option(HD_NATIVE "Optimise for the processor of the build machine (-march=native)" ON)

add_compile_options(-Wall -Wextra -Wshadow -Wno-unused-parameter
                    $<$<COMPILE_LANGUAGE:C>:-Wstrict-prototypes>
                    $<$<COMPILE_LANGUAGE:C>:-Wmissing-prototypes>)
if(HD_NATIVE)
  include(CheckCCompilerFlag)
  check_c_compiler_flag(-march=native HD_HAVE_MARCH_NATIVE)
  if(HD_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
if(HD_WERROR)
  add_compile_options(-Werror)
endif()
if(HD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_definitions(_XOPEN_SOURCE=700 HD_VERSION="${PROJECT_VERSION}")

find_package(PkgConfig REQUIRED)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(COLAMD_LIBRARY colamd REQUIRED)
find_library(BTF_LIBRARY btf REQUIRED)
find_library(SSCONFIG_LIBRARY suitesparseconfig REQUIRED)
find_package(LAPACK REQUIRED)
if(HD_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)   # MPIEXEC_EXECUTABLE: also the tests' mpirun
endif()

include(GNUInstallDirs)
set(HD_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/plugins)
set(HD_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/hoistdyn)

add_subdirectory(core)
add_subdirectory(backends)
add_subdirectory(ode_plugin)
add_subdirectory(bullet_plugin)
add_subdirectory(analysis)
add_subdirectory(report)
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
