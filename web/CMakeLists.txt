# The WebAssembly build of flexarm's core (docs/web.md): the concerns a run needs, compiled from
# the same sources and the same src/flexarm/<concern>/CMakeLists.txt as the native build, plus
# one binding file (bindings.cpp, embind), linked into flexarm.js with the wasm embedded.
# scripts/build-web.sh configures it with emcmake and the prefix of scripts/build-web-deps.sh:
#   emcmake cmake -S web -B build/web-cmake -DCMAKE_FIND_ROOT_PATH=$FLEXARM_WEB_PREFIX ...
# It is a project of its own rather than an option of the top-level one, so that the native
# build's CMakeLists.txt stays as it is; only the list of concerns is repeated here.
cmake_minimum_required(VERSION 3.25)

# The version is the native project's (its project() call).
file(READ ${CMAKE_CURRENT_LIST_DIR}/../CMakeLists.txt flexarm_top)
string(REGEX MATCH "project\\(flexarm VERSION ([0-9.]+)" flexarm_match "${flexarm_top}")
if(NOT flexarm_match)
  message(FATAL_ERROR "web/CMakeLists.txt: no 'project(flexarm VERSION X.Y.Z' in ../CMakeLists.txt")
endif()
project(flexarm_web VERSION ${CMAKE_MATCH_1} LANGUAGES CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is the WebAssembly build: configure it with emcmake (scripts/build-web.sh)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(FLEXARM_ROOT ${CMAKE_CURRENT_LIST_DIR}/..)

# C++ exceptions carry every error message (a bad scenario is an InputError): one mode for every
# object and the link, the one yaml-cpp was built with (build-web-deps.sh's FLEXARM_WEB_EH_FLAG).
set(FLEXARM_WEB_EH_FLAG -fwasm-exceptions CACHE STRING "-fwasm-exceptions or -fexceptions")
add_compile_options(${FLEXARM_WEB_EH_FLAG})
add_link_options(${FLEXARM_WEB_EH_FLAG})
# Two WebAssembly features every current browser has (Chrome 75, Firefox 79, Safari 15): memory.copy
# and memory.fill for memcpy and memset, and float-to-int conversions without the guards that
# keep them from trapping. Neither changes a floating-point result; on study 2 neither changed
# the run's time measurably (within this machine's noise, a few per cent).
add_compile_options(-mbulk-memory -mnontrapping-fptoint)
add_link_options(-mbulk-memory -mnontrapping-fptoint)

# Link-time optimisation across the concerns (as one program: inlining over the library's static
# archives; study 2 about 4 % faster); FLEXARM_WEB_LTO=OFF for a quicker link.
option(FLEXARM_WEB_LTO "Compile and link with -flto" ON)
if(FLEXARM_WEB_LTO)
  add_compile_options(-flto)
  add_link_options(-flto)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# Dragonbox (header-only here) gives common/format.cpp the digits std::to_chars would.
find_path(FLEXARM_DRAGONBOX_INCLUDE_DIR dragonbox/dragonbox.h REQUIRED)

add_library(flexarm_warnings INTERFACE)
target_compile_options(flexarm_warnings INTERFACE -Wall -Wextra -Wpedantic)

configure_file(${FLEXARM_ROOT}/src/flexarm/common/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/flexarm/common/version.hpp @ONLY)

# As the top-level CMakeLists.txt defines it, with the sources found in the source tree.
function(flexarm_add_concern name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(flexarm_${name} STATIC ${ARG_SOURCES})
  target_include_directories(flexarm_${name} PUBLIC ${FLEXARM_ROOT}/src
                             ${PROJECT_BINARY_DIR}/include)
  target_link_libraries(flexarm_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS}
                        PRIVATE flexarm_warnings ${ARG_PRIVATE_DEPENDS})
endfunction()

# What a run needs, bottom to top (docs/architecture.md); not the studies, sweeps (threads) or the
# command line.
set(FLEXARM_WEB_CONCERNS common model dynamics outputs modal shaping trajectory control command
                         simulate io pipeline)
foreach(concern ${FLEXARM_WEB_CONCERNS})
  add_subdirectory(${FLEXARM_ROOT}/src/flexarm/${concern} ${PROJECT_BINARY_DIR}/concerns/${concern})
endforeach()
target_include_directories(flexarm_common SYSTEM PRIVATE ${FLEXARM_DRAGONBOX_INCLUDE_DIR})

# flexarm.js: the module (MODULARIZE: createFlexarmModule()) with the wasm inside as base64
# (SINGLE_FILE: a page opened from file:// cannot fetch a separate .wasm), followed by api.js,
# which makes the `flexarm` object of it (window.flexarm, or module.exports under Node).
add_executable(flexarm_web bindings.cpp)
set_target_properties(flexarm_web PROPERTIES OUTPUT_NAME flexarm SUFFIX .js)
list(TRANSFORM FLEXARM_WEB_CONCERNS PREPEND flexarm_ OUTPUT_VARIABLE flexarm_web_targets)
target_link_libraries(flexarm_web PRIVATE ${flexarm_web_targets} flexarm_warnings
                      nlohmann_json::nlohmann_json yaml-cpp)
target_link_options(flexarm_web PRIVATE
  -lembind
  -sMODULARIZE=1 -sEXPORT_NAME=createFlexarmModule
  -sALLOW_MEMORY_GROWTH=1
  -sENVIRONMENT=web,node
  -sSINGLE_FILE=1
  # The page passes scenarios as text and reads nothing from files: no file system in the JS
  # glue, and Emscripten's small allocator (the run allocates its buffers up front, not per step).
  -sFILESYSTEM=0 -sMALLOC=emmalloc
  "SHELL:--extern-post-js ${CMAKE_CURRENT_LIST_DIR}/api.js")
set_property(TARGET flexarm_web APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/api.js)
