cmake_minimum_required(VERSION 3.25)
project(OverCoatVDB VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

set(OVERCOAT_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (address,undefined or thread); empty for none")
option(OVERCOAT_BUILD_TESTS "Build the Catch2 tests" ON)
option(OVERCOAT_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow=local)
if(OVERCOAT_SANITIZE)
  add_compile_options(-fsanitize=${OVERCOAT_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${OVERCOAT_SANITIZE})
endif()

# OpenVDB ships its find module inside libopenvdb-dev.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenVDB REQUIRED)

include_directories(${PROJECT_SOURCE_DIR}/src)

add_subdirectory(src)
if(OVERCOAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OVERCOAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
