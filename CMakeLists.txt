cmake_minimum_required(VERSION 3.18)
project(swivel VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

option(SWIVEL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SWIVEL_BUILD_BENCH "Build the Google Benchmark target" ON)

# Executables land in build/ so that the README's build/swivel holds.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Where the built-in robot files live; the binary finds them without any
# install step (a relative --robot PATH.yaml still works from anywhere).
set(SWIVEL_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets")

add_subdirectory(analysis)
add_subdirectory(meshes)
add_subdirectory(render)
add_subdirectory(reports)
add_subdirectory(app)

if(SWIVEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
