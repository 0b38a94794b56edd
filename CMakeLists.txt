cmake_minimum_required(VERSION 3.22)
project(soccerbench VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SB_WITH_OSMESA "Build the OSMesa camera renderer" ON)
option(SB_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SB_WERROR "Treat warnings as errors (CI builds)" OFF)
option(SB_FUZZ "Build the libFuzzer programs (clang; with ASan and UBSan)" OFF)

# -ffp-contract=off: no fused multiply-add, so the same seed gives the same
# result bit for bit whatever the optimiser decides.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC 12 reports -Wrestrict falsely on "literal" + std::string at -O2/-O3
# (GCC bug 105329); it would break -Werror builds on correct code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(SB_WERROR)
  add_compile_options(-Werror)
endif()
# The sanitizer build type: -O1 compiles in about half the time of -O3 under ASan
# and keeps stacks readable; -g1 gives file:line in reports without full debug
# info; NDEBUG is off and libstdc++ checks every operator[] and front()/back().
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "Flags of the Sanitize build type")
if(SB_SANITIZE)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SB_FUZZ)
  # Every library instrumented for coverage; the programs link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)
# Asio (standalone, header only): Debian's libasio-dev.
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
if(SB_WITH_OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

# Adds the per-module subfolders of the current folder (tests/, benchmarks/);
# the camera's only when it is built.
function(sb_add_module_subdirs)
  foreach(module IN LISTS ARGN)
    if(module STREQUAL "camera" AND NOT SB_WITH_OSMESA)
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endfunction()

# Install layout (GNUInstallDirs): bin/soccerbench, its helpers in libexec/soccerbench/,
# its data in share/soccerbench/. The program finds both relative to itself
# (common/locations.h), so these relative paths are compiled in; rules: cmake/install.cmake.
include(GNUInstallDirs)
set(SB_INSTALL_HELPERDIR ${CMAKE_INSTALL_LIBEXECDIR}/soccerbench)
set(SB_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/soccerbench)
file(RELATIVE_PATH SB_HELPER_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBEXECDIR}/soccerbench)
file(RELATIVE_PATH SB_DATA_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/soccerbench)

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(sim/camera)
add_subdirectory(vision)
add_subdirectory(vision/predict)
add_subdirectory(controller)
add_subdirectory(match)
add_subdirectory(codec)
add_subdirectory(io)
add_subdirectory(bench)
add_subdirectory(report)
add_subdirectory(net)
add_subdirectory(tools)

if(SB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# cmake --install and cpack -G DEB (after the targets they install).
include(cmake/install.cmake)
