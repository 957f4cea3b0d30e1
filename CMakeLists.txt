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
set(OVERCOAT_NO_SANITIZE "" CACHE STRING "Checks for -fno-sanitize= taken out of OVERCOAT_SANITIZE; empty for none")
option(OVERCOAT_BUILD_TESTS "Build the Catch2 tests" ON)
option(OVERCOAT_BUILD_BENCH "Build the benchmarks" ON)
option(OVERCOAT_FUZZ "Build only the libFuzzer targets (clang), instrumented" OFF)
option(OVERCOAT_BUILD_PYTHON "Build the `overcoat` Python module (pybind11) and its tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wshadow=local)
endif()
if(OVERCOAT_FUZZ)
  # Fuzzing build: libraries instrumented for coverage and checked by ASan and UBSan.
  set(OVERCOAT_BUILD_TESTS OFF)
  set(OVERCOAT_BUILD_BENCH OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1
                      -fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OVERCOAT_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding fails the test instead of scrolling past.
  # -O1 and line tables (-g1): what sanitizer reports need (file:line stacks), at a third of
  # the compile time of -O2 -g on OpenVDB's and nlohmann's templates (docs/hardening.md).
  add_compile_options(-fsanitize=${OVERCOAT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${OVERCOAT_SANITIZE} -fno-sanitize-recover=all)
  if(OVERCOAT_NO_SANITIZE)
    add_compile_options(-fno-sanitize=${OVERCOAT_NO_SANITIZE})
    add_link_options(-fno-sanitize=${OVERCOAT_NO_SANITIZE})
  endif()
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
# glTF export (src/render/gltf_export.cpp); Debian builds tinygltf as a shared library.
find_package(TinyGLTF REQUIRED)
if(OVERCOAT_BUILD_PYTHON AND NOT OVERCOAT_FUZZ)
  # Debian's interpreter, whose python3-numpy and python3-pytest the tests use, even when
  # another python3 (pyenv, a venv) comes first on PATH.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  # The module is a shared object that links our static libraries: they must be
  # position-independent. -fno-semantic-interposition keeps GCC inlining our own functions
  # as it does under the default -fPIE.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

include_directories(${PROJECT_SOURCE_DIR}/src)

add_subdirectory(src)
if(OVERCOAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OVERCOAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(OVERCOAT_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
