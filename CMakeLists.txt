cmake_minimum_required(VERSION 3.25)
project(SutureSim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SUTURESIM_WERROR "Treat warnings as errors" ON)
set(SUTURESIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(SUTURESIM_WERROR)
  list(APPEND SUTURESIM_WARNINGS -Werror)
endif()

# Built and run on the same machine (a developer's or CI's): let Eigen use its vector units.
option(SUTURESIM_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
if(SUTURESIM_NATIVE)
  # AVX-512 stays off: GCC 12 warns falsely inside its own AVX-512 headers with Eigen.
  add_compile_options(-march=native -mno-avx512f)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)

add_subdirectory(engine)
add_subdirectory(exercises)
add_subdirectory(tools)
add_subdirectory(app)

enable_testing()
find_package(GTest REQUIRED)
add_subdirectory(tests)

find_package(benchmark REQUIRED)
add_subdirectory(bench)
