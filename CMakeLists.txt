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
option(CAPSIM_WERROR "Treat compiler warnings as errors (scripts/test, i.e. CI, turns it on)" OFF)

if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # -O3 without -ffast-math: results must not depend on re-association.
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt and pow need not set errno (nothing here reads it after them): GCC then emits a bare
# sqrtsd, without the branch and library call for negative arguments in every pair and bond.
# The results are the same to the last bit.
set(CAPSIM_MATH_FLAGS -fno-math-errno -fno-trapping-math)
add_compile_options(${CAPSIM_MATH_FLAGS})
string(REPLACE ";" " " CAPSIM_MATH_FLAGS_TEXT "${CAPSIM_MATH_FLAGS}")
if(CAPSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(CAPSIM_NATIVE)
  add_compile_options(-march=native)
endif()
if(CAPSIM_SANITIZE)
  # Any UB report is fatal, so that a test under the sanitizers fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
# GCC's static libgomp in place of libgomp.so: libgomp reads OMP_WAIT_POLICY and GOMP_SPINCOUNT in its
# constructor, and only a constructor in the same image can be ordered before it (by init priority),
# which is how capsim sets its wait default without re-executing itself (src/app/omp_wait_defaults.hpp).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgomp.a OUTPUT_VARIABLE CAPSIM_LIBGOMP_STATIC
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_target_property(CAPSIM_OPENMP_LIBS OpenMP::OpenMP_CXX INTERFACE_LINK_LIBRARIES)
  if(IS_ABSOLUTE "${CAPSIM_LIBGOMP_STATIC}" AND EXISTS "${CAPSIM_LIBGOMP_STATIC}" AND CAPSIM_OPENMP_LIBS MATCHES
                                                                                       "libgomp\\.so")
    list(TRANSFORM CAPSIM_OPENMP_LIBS REPLACE ".*libgomp\\.so$" "${CAPSIM_LIBGOMP_STATIC}")
    set_target_properties(OpenMP::OpenMP_CXX PROPERTIES INTERFACE_LINK_LIBRARIES "${CAPSIM_OPENMP_LIBS}")
  else()
    message(WARNING "no static libgomp (${CAPSIM_LIBGOMP_STATIC}): capsim's OpenMP wait default cannot be set "
                    "before libgomp starts, so runs keep libgomp's own (docs/performance.md, \"Under load\")")
  endif()
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

string(TIMESTAMP CAPSIM_BUILD_DATE "%Y-%m-%d" UTC)
configure_file(src/common/version.hpp.in ${CMAKE_BINARY_DIR}/generated/capsim/version.hpp @ONLY)
# docs/file-format.md.in (the prose of docs/file-format.md) compiled in, for `capsim file-format-doc`.
file(READ docs/file-format.md.in CAPSIM_FILE_FORMAT_TEMPLATE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS docs/file-format.md.in)
configure_file(src/io/file_format_template.hpp.in ${CMAKE_BINARY_DIR}/generated/capsim/file_format_template.hpp @ONLY)

# One static library per layer, bottom first; each links the layer below it,
# so it sees everything beneath and nothing above (a symbol used against the
# layers does not link). The folders, in this order, are also the order that
# scripts/check_layers.py enforces on every #include before anything compiles
# (target capsim_layers; ctest `layers`): a file may include its own folder or
# one listed earlier. ARCHITECTURE.md draws the same house.
set(CAPSIM_LAYERS_FILE ${CMAKE_BINARY_DIR}/layers.txt)
file(WRITE ${CAPSIM_LAYERS_FILE} "")
set(CAPSIM_PREVIOUS_LAYER "")
function(capsim_layer name)
  set(sources "")
  foreach(folder ${ARGN})
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${folder}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  list(FILTER sources EXCLUDE REGEX ".*/src/app/main\\.cpp$")
  add_library(${name} STATIC ${sources})
  add_dependencies(${name} capsim_layers)
  if(CAPSIM_PREVIOUS_LAYER)
    target_link_libraries(${name} PUBLIC ${CAPSIM_PREVIOUS_LAYER})
  endif()
  list(JOIN ARGN " " folders)
  file(APPEND ${CAPSIM_LAYERS_FILE} "${name}: ${folders}\n")
  set(CAPSIM_PREVIOUS_LAYER ${name} PARENT_SCOPE)
endfunction()

add_custom_target(capsim_layers ALL
                  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${CAPSIM_LAYERS_FILE}
                          ${PROJECT_SOURCE_DIR}
                  COMMENT "Checking that no #include points up the layers")

# The binary's provenance (src/common/provenance.hpp): commit, dirty flag and physics fingerprint,
# made at every build by cmake/provenance.cmake and rewritten only when they change.
string(TOUPPER "${CMAKE_BUILD_TYPE}" CAPSIM_BUILD_TYPE_UPPER)
get_directory_property(CAPSIM_COMPILE_OPTIONS COMPILE_OPTIONS)
string(REPLACE ";" " " CAPSIM_COMPILE_OPTIONS "${CAPSIM_COMPILE_OPTIONS}")
set(CAPSIM_PROVENANCE_CPP ${CMAKE_BINARY_DIR}/generated/provenance_data.cpp)
add_custom_target(capsim_provenance ALL
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CAPSIM_PROVENANCE_CPP}
                          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
                          "-DFLAGS=${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CAPSIM_BUILD_TYPE_UPPER}} ${CAPSIM_COMPILE_OPTIONS}"
                          -P ${PROJECT_SOURCE_DIR}/cmake/provenance.cmake
                  BYPRODUCTS ${CAPSIM_PROVENANCE_CPP}
                  COMMENT "Provenance: commit, dirty flag, physics fingerprint")
capsim_layer(capsim_base common config)
target_sources(capsim_base PRIVATE ${CAPSIM_PROVENANCE_CPP})
add_dependencies(capsim_base capsim_provenance)
target_include_directories(capsim_base PUBLIC src ${CMAKE_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
target_compile_definitions(capsim_base PUBLIC CAPSIM_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} ${CAPSIM_MATH_FLAGS_TEXT}")
target_link_libraries(capsim_base PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen ${HDF5_LIBRARIES}
                      Boost::program_options nlohmann_json::nlohmann_json)
capsim_layer(capsim_model particles neighbor kernels scene)
capsim_layer(capsim_terms forces sph lsm repulsion gravity coupling terms)
capsim_layer(capsim_simulation integrate plates simulation)
capsim_layer(capsim_analysis analysis)
capsim_layer(capsim_io io)
capsim_layer(capsim_lammps lammps)
capsim_layer(capsim_run run)
capsim_layer(capsim_design design)
# render/ (its own CMakeLists.txt) sits here: it reads run files through capsim_io.
file(APPEND ${CAPSIM_LAYERS_FILE} "capsim_render: render\n")
set(CAPSIM_BELOW_RENDER ${CAPSIM_PREVIOUS_LAYER})
capsim_layer(capsim_app app)
# Everything but the command's main(): what the tests link.
add_library(capsim_core INTERFACE)
target_link_libraries(capsim_core INTERFACE capsim_app)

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
