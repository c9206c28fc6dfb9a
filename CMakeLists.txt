cmake_minimum_required(VERSION 3.25)
project(flexarm VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Planar serial robot arms with flexible links: dynamics, control, shaping")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Every library goes into the shared libflexarm and the Python module as well as the executable.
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

include(GNUInstallDirs)
# Where the Python package installs, relative to the prefix (Debian's layout for /usr/bin/python3);
# the tool looks for it there beside its own bin/.
set(FLEXARM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Install folder of the Python package, relative to the prefix")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# simulate/sundials_operations.cpp fills SUNDIALS 6's operation tables; version 7 changed them.
find_package(SUNDIALS 6.4 REQUIRED)
if(SUNDIALS_VERSION VERSION_GREATER_EQUAL 7)
  message(FATAL_ERROR "flexarm needs SUNDIALS 6 (6.4 or later 6.x), found ${SUNDIALS_VERSION}")
endif()
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Warnings are part of the build contract: every target is compiled with them.
add_library(flexarm_warnings INTERFACE)
target_compile_options(flexarm_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(FLEXARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version, for `flexarm --version` and the Python package.
configure_file(src/flexarm/common/version.hpp.in ${PROJECT_BINARY_DIR}/include/flexarm/common/version.hpp
               @ONLY)

# One static library per concern (src/flexarm/<concern>), each linking only the concerns it
# stands on, so that the dependency graph is the architecture (docs/architecture.md).
function(flexarm_add_concern name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(flexarm_${name} STATIC ${ARG_SOURCES})
  target_include_directories(flexarm_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
  target_link_libraries(flexarm_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS}
                        PRIVATE flexarm_warnings ${ARG_PRIVATE_DEPENDS})
endfunction()

# Concerns in dependency order; each folder must exist.
set(FLEXARM_CONCERNS common model dynamics outputs modal shaping trajectory control command simulate io
                     pipeline calibration optimize studies sweep)
foreach(concern ${FLEXARM_CONCERNS})
  add_subdirectory(src/flexarm/${concern})
endforeach()
list(TRANSFORM FLEXARM_CONCERNS PREPEND flexarm_ OUTPUT_VARIABLE FLEXARM_CONCERN_TARGETS)
add_library(flexarm_lib INTERFACE)
target_link_libraries(flexarm_lib INTERFACE ${FLEXARM_CONCERN_TARGETS})

# The command-line tool. It finds its data (share/flexarm) and the Python package beside itself,
# in the build tree as in an installed prefix (cli/installation.cpp).
add_executable(flexarm)
add_subdirectory(src/flexarm/cli)
target_link_libraries(flexarm PRIVATE flexarm_lib flexarm_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(flexarm PRIVATE
                           FLEXARM_PYTHON_INSTALL_DIR="${FLEXARM_PYTHON_INSTALL_DIR}")
# The build tree laid out as an installed prefix where the tool looks for its data:
# build/<preset>/share/flexarm/scenarios is the source tree's scenarios/.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/flexarm)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_BINARY_DIR}/share/flexarm/scenarios
     SYMBOLIC)

# libflexarm.so: every concern in one shared library, what the installed CMake package
# (flexarm::flexarm) and C++ programs of users link.
add_library(flexarm_shared SHARED src/flexarm/flexarm.cpp)
foreach(concern ${FLEXARM_CONCERN_TARGETS})
  target_sources(flexarm_shared PRIVATE $<TARGET_OBJECTS:${concern}>)
endforeach()
target_link_libraries(flexarm_shared PUBLIC Eigen3::Eigen
                      PRIVATE yaml-cpp SUNDIALS::cvodes SUNDIALS::nvecserial
                              SUNDIALS::sunmatrixdense Threads::Threads flexarm_warnings)
target_include_directories(flexarm_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(flexarm_shared PROPERTIES OUTPUT_NAME flexarm EXPORT_NAME flexarm
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_library(flexarm::flexarm ALIAS flexarm_shared)

if(FLEXARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLEXARM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FLEXARM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FLEXARM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- Installation: cmake --install build/release --prefix P ------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS flexarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS flexarm_shared EXPORT flexarmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers: what a user programs against (flexarm.hpp includes them all), each
# compiling on its own with Eigen's headers alone (tests/install/test_install.sh checks both).
# The rest of the tree is private: the scenario reader's YAML, the integrator's SUNDIALS, the
# studies, sweeps and the command line.
set(FLEXARM_PUBLIC_HEADERS
    flexarm.hpp
    common/error.hpp common/names.hpp
    model/model.hpp model/beam_modes.hpp
    dynamics/dynamics.hpp dynamics/workspace.hpp
    modal/modal.hpp
    outputs/outputs.hpp
    control/command.hpp control/controller.hpp control/digital_controller.hpp control/lqr.hpp
    control/settings.hpp
    command/commands.hpp command/shaped_command.hpp
    shaping/shaper.hpp shaping/designs.hpp shaping/residual_vibration.hpp shaping/shape_samples.hpp
    trajectory/trajectory.hpp trajectory/path.hpp trajectory/spec.hpp trajectory/kinematics.hpp
    trajectory/path_inverse_kinematics.hpp trajectory/joint_trajectory.hpp trajectory/timing.hpp
    simulate/simulator.hpp simulate/settings.hpp
    io/scenario.hpp io/overrides.hpp
    pipeline/run.hpp pipeline/result.hpp pipeline/figures.hpp
    calibration/sensitivities.hpp calibration/fit.hpp optimize/timing_problem.hpp)
foreach(header ${FLEXARM_PUBLIC_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES src/flexarm/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexarm/${folder})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/include/flexarm/common/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexarm/common)
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/flexarm)
set(FLEXARM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
install(EXPORT flexarmTargets NAMESPACE flexarm:: DESTINATION ${FLEXARM_CMAKE_DIR})
configure_package_config_file(cmake/flexarmConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/flexarmConfig.cmake
                              INSTALL_DESTINATION ${FLEXARM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/flexarmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/flexarmConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/flexarmConfigVersion.cmake
        DESTINATION ${FLEXARM_CMAKE_DIR})
