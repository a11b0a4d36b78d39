cmake_minimum_required(VERSION 3.25)
project(kicktrack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KICKTRACK_WERROR "Treat warnings as errors" OFF)
option(KICKTRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KICKTRACK_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(KICKTRACK_SANITIZE "Build with ASan + UBSan" OFF)
option(KICKTRACK_BUILD_PYTHON "Build the Python module (python/, docs/python.md) when pybind11 is found" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# The Python module needs pybind11 and the headers of the Python it is for:
# Debian's /usr/bin/python3 unless -DPython3_EXECUTABLE says otherwise (its
# numpy, pandas and pytest are the ones scripts/apt-packages.txt installs).
set(KICKTRACK_PYTHON OFF)
if(KICKTRACK_BUILD_PYTHON AND NOT KICKTRACK_SANITIZE)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(pybind11_FOUND)
    set(KICKTRACK_PYTHON ON)
  else()
    message(STATUS "kicktrack: pybind11 or the Python headers not found, the Python module is not built "
                   "(apt-get install pybind11-dev python3-dev)")
  endif()
endif()

# Common warning/sanitizer flags for every project target.
add_library(kicktrack_options INTERFACE)
target_compile_options(kicktrack_options INTERFACE -Wall -Wextra -Wpedantic
  # g++ 12 reports -Wrestrict false positives inside libstdc++ for "literal" + std::string (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(KICKTRACK_WERROR)
  target_compile_options(kicktrack_options INTERFACE -Werror)
endif()
if(KICKTRACK_SANITIZE)
  # every UBSan finding stops the program (a failed test), as an ASan one does; g++ 12's
  # -Wmaybe-uninitialized under ASan reports values inside libstdc++'s <regex> and Eigen's fixed-size
  # transposes that are always set (the instrumentation hides the stores from the analysis)
  target_compile_options(kicktrack_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                     -fno-omit-frame-pointer
                                                     $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(kicktrack_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(kicktrack_options INTERFACE $<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)

include(cmake/KicktrackModule.cmake)
add_subdirectory(src/kicktrack)
add_subdirectory(app)
if(KICKTRACK_PYTHON)
  add_subdirectory(python)
endif()

if(KICKTRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# bench/ always declares the scoring libraries (bench_tests uses them); its programs when KICKTRACK_BUILD_BENCH.
add_subdirectory(bench)
