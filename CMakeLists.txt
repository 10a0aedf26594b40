cmake_minimum_required(VERSION 3.25)
project(inlane VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# -DINLANE_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer (any UB aborts the
# test that meets it; float-cast-overflow catches static_cast<int>(NaN or 1e308)), e.g.
#   cmake -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DINLANE_SANITIZE=ON && ctest -L unit
# -DINLANE_FUZZ=ON (clang only): everything built with libFuzzer's coverage hooks and the
# fuzz targets of tests/fuzz/ added (see tests/fuzz/README.md).
option(INLANE_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INLANE_FUZZ "libFuzzer targets in tests/fuzz (clang)" OFF)
if(INLANE_SANITIZE)
  set(INLANE_SANITIZERS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_compile_options(${INLANE_SANITIZERS} -fno-omit-frame-pointer -g)
  add_link_options(${INLANE_SANITIZERS})
endif()
if(INLANE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INLANE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# SUMO's Debian package ships its CMake config outside the default search path.
list(APPEND CMAKE_PREFIX_PATH /usr/share/sumo/cmake)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED CONFIG)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)
find_package(EXPAT REQUIRED)  # SUMO's tripinfo.xml (sim/io/tripinfo.cpp)
find_package(SUMO REQUIRED CONFIG)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

include(GNUInstallDirs)

# Every program loads the reference BLAS and LAPACK (packages libblas3, liblapack3) ahead
# of the libblas.so.3 that the system's alternatives select. Ipopt's MUMPS is their only
# user. A fresh Debian 12 selects OpenBLAS (coinor-libipopt-dev pulls libopenblas-dev),
# whose results change in the last bits with where its arrays lie in memory, and that
# changes with the number of planning threads: fleet runs differed between 1 and 3
# threads there (README "Fleets"). The reference BLAS is reproducible and no slower on
# Phase II's small fronts. DT_RPATH, not RUNPATH: only DT_RPATH also serves MUMPS's own
# dependency on libblas.so.3.
set(INLANE_REFERENCE_BLAS_DIRS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/blas
                               /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/lapack)
list(APPEND CMAKE_BUILD_RPATH ${INLANE_REFERENCE_BLAS_DIRS})
list(APPEND CMAKE_INSTALL_RPATH ${INLANE_REFERENCE_BLAS_DIRS})
add_link_options(LINKER:--disable-new-dtags)
enable_testing()

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(nets)
add_subdirectory(examples)
add_subdirectory(tests)
if(INLANE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
