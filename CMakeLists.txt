cmake_minimum_required(VERSION 3.25)
project(flexarm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXARM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLEXARM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FLEXARM_BUILD_PYTHON "Build the pybind11 module" OFF)
option(FLEXARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLEXARM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang++; see scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(dragonbox 1.1 REQUIRED)
find_package(Threads REQUIRED)

# SUNDIALS and yaml-cpp from their static archives (Debian's -dev packages ship them), and the
# flexarm executable linked statically: the process then loads no shared library at all, which
# takes about 3 ms off every `flexarm run` (docs/performance.md, docs/dependencies.md). A shared object (the Python module) cannot take Debian's yaml-cpp archive
# (not position-independent), so the choice is made per final target: one that sets the property
# FLEXARM_SHARED_THIRD_PARTY links the shared libraries. Off for the sanitizer and fuzzer builds.
option(FLEXARM_STATIC_THIRD_PARTY "Link SUNDIALS and yaml-cpp statically, and the executable wholly" ON)
set(FLEXARM_SHARED_SUNDIALS SUNDIALS::cvode SUNDIALS::nvecserial
                            SUNDIALS::sunmatrixdense)
set(FLEXARM_SUNDIALS ${FLEXARM_SHARED_SUNDIALS})
set(FLEXARM_YAML_CPP yaml-cpp)
set(FLEXARM_LINK_STATICALLY OFF)
if(FLEXARM_STATIC_THIRD_PARTY AND NOT FLEXARM_SANITIZE AND NOT FLEXARM_BUILD_FUZZERS)
  find_library(FLEXARM_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
  if(TARGET SUNDIALS::cvode_static AND TARGET SUNDIALS::nvecserial_static AND FLEXARM_YAML_CPP_ARCHIVE)
    set(FLEXARM_LINK_STATICALLY ON)
    add_library(flexarm_yaml_cpp_archive STATIC IMPORTED)
    set_target_properties(flexarm_yaml_cpp_archive PROPERTIES
      IMPORTED_LOCATION ${FLEXARM_YAML_CPP_ARCHIVE}
      INTERFACE_INCLUDE_DIRECTORIES "$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>")
    set(shared "$<BOOL:$<TARGET_PROPERTY:FLEXARM_SHARED_THIRD_PARTY>>")
    add_library(flexarm_third_party_sundials INTERFACE)
    foreach(library cvode nvecserial sunmatrixdense)
      target_link_libraries(flexarm_third_party_sundials INTERFACE
        "$<IF:${shared},SUNDIALS::${library},SUNDIALS::${library}_static>")
    endforeach()
    add_library(flexarm_third_party_yaml_cpp INTERFACE)
    target_link_libraries(flexarm_third_party_yaml_cpp INTERFACE
      "$<IF:${shared},yaml-cpp,flexarm_yaml_cpp_archive>")
    set(FLEXARM_SUNDIALS flexarm_third_party_sundials)
    set(FLEXARM_YAML_CPP flexarm_third_party_yaml_cpp)
  endif()
endif()

# Warnings are part of the build contract: every target is compiled with them.
add_library(flexarm_warnings INTERFACE)
target_compile_options(flexarm_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(FLEXARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# One static library per concern (src/flexarm/<concern>), each linking only the concerns it
# stands on, so that the dependency graph is the architecture: shaping and trajectory know nothing
# of the arm; dynamics knows the model; simulate knows dynamics and control; io and cli on top.
function(flexarm_add_concern name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(flexarm_${name} STATIC ${ARG_SOURCES})
  target_include_directories(flexarm_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(flexarm_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS}
                        PRIVATE flexarm_warnings ${ARG_PRIVATE_DEPENDS})
endfunction()

# Concerns added in dependency order.
set(FLEXARM_CONCERNS model dynamics modal shaping trajectory control reference simulate io pipeline studies sweep)
foreach(concern ${FLEXARM_CONCERNS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/flexarm/${concern}/CMakeLists.txt)
    add_subdirectory(src/flexarm/${concern})
  endif()
endforeach()
add_library(flexarm_lib INTERFACE)
foreach(concern ${FLEXARM_CONCERNS})
  if(TARGET flexarm_${concern})
    target_link_libraries(flexarm_lib INTERFACE flexarm_${concern})
  endif()
endforeach()
target_compile_definitions(flexarm_lib INTERFACE FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(flexarm)
add_subdirectory(src/flexarm/cli)
target_link_libraries(flexarm PRIVATE flexarm_lib flexarm_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# The executable fully static (glibc's libc.a and libm.a from libc6-dev as well): no dynamic loader,
# no shared library to map and relocate at start, about 1 ms less per `flexarm run` on the virtual
# machines measured, where each of the loader's page faults costs ~11 us (docs/performance.md,
# "The process"). The price is a fixed load address (a static PIE cannot be made with Debian's
# yaml-cpp archive, which is not position-independent); -DFLEXARM_STATIC_THIRD_PARTY=OFF builds
# a position-independent executable on shared libraries instead.
if(FLEXARM_LINK_STATICALLY)
  target_link_options(flexarm PRIVATE -static)
endif()
# Drop the unreferenced sections of the archives: 4.3 -> 3.4 MB, about 0.4 ms less start-up.
target_link_options(flexarm PRIVATE -Wl,--gc-sections)

if(FLEXARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLEXARM_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FLEXARM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FLEXARM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
