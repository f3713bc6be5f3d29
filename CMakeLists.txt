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

# One instruction set for every build, not the building machine's (-march=native): floating point
# then rounds alike on every machine (the same contractions into FMA, the same vector code), so a
# recording made on one machine replays to the same state hashes on another. x86-64-v3 (AVX2, FMA)
# is on every x86 machine of the last decade; empty keeps the compiler's default.
set(SUTURESIM_ISA "x86-64-v3" CACHE STRING "Instruction set the build targets (-march=...)")
if(SUTURESIM_ISA)
  add_compile_options(-march=${SUTURESIM_ISA})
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
