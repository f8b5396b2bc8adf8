cmake_minimum_required(VERSION 3.20)
project(capsim VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CAPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CAPSIM_NATIVE "Tune for the build machine (-march=native)" OFF)
option(CAPSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CAPSIM_WITH_RENDER "Build the OSMesa renderer (render/)" ON)

if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # -O3 without -ffast-math: results must not depend on re-association.
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
if(CAPSIM_NATIVE)
  add_compile_options(-march=native)
endif()
if(CAPSIM_SANITIZE)
  # Any UB report is fatal, so that a test under the sanitizers fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

string(TIMESTAMP CAPSIM_BUILD_DATE "%Y-%m-%d" UTC)
configure_file(src/common/version.hpp.in ${CMAKE_BINARY_DIR}/generated/capsim/version.hpp @ONLY)

file(GLOB_RECURSE CAPSIM_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER CAPSIM_CORE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(capsim_core STATIC ${CAPSIM_CORE_SOURCES})
target_include_directories(capsim_core PUBLIC src ${CMAKE_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
target_compile_definitions(capsim_core PUBLIC CAPSIM_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
target_link_libraries(capsim_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen ${HDF5_LIBRARIES}
                      Boost::program_options nlohmann_json::nlohmann_json)

add_executable(capsim src/app/main.cpp)
target_link_libraries(capsim PRIVATE capsim_core)
if(CAPSIM_WITH_RENDER AND EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
  target_link_libraries(capsim PRIVATE capsim_render)
  target_compile_definitions(capsim PRIVATE CAPSIM_WITH_RENDER)
endif()

if(CAPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
