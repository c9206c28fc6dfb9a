# The Python package: the pybind11 extension _flexarm and the pure-Python package flexarm around
# it, laid out in ${CMAKE_BINARY_DIR}/python/flexarm so that
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import flexarm"
# works straight after the build, and installed as P/lib/python3/dist-packages/flexarm (Debian's
# layout for /usr/bin/python3). Debian's interpreter (with numpy, matplotlib, scipy and pytest)
# is the target unless the user names another one.
if(NOT DEFINED PYTHON_EXECUTABLE AND NOT DEFINED Python_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the flexarm module")
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the flexarm module")
endif()
find_package(pybind11 2.6 CONFIG REQUIRED
             HINTS /usr/lib/cmake/pybind11 /usr/lib/python3/dist-packages/pybind11/share/cmake/pybind11)

set(FLEXARM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/flexarm)

# Several translation units so that an edit recompiles only part of the Eigen-heavy bindings.
# NO_EXTRAS: no link-time optimisation (it doubles the link time for nothing measurable here).
pybind11_add_module(_flexarm NO_EXTRAS src/module.cpp src/bind_arm.cpp src/bind_motion.cpp
                    src/bind_result.cpp src/bind_control.cpp src/bind_sweep.cpp
                    src/bind_optimize.cpp)
target_link_libraries(_flexarm PRIVATE flexarm_sweep flexarm_calibration flexarm_optimize flexarm_pipeline flexarm_modal flexarm_shaping
                      flexarm_trajectory flexarm_warnings)
set_target_properties(_flexarm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FLEXARM_PYTHON_PACKAGE_DIR})

# The pure-Python modules, copied beside the extension (re-copied when they change): the package
# flexarm and its subpackages flexarm.figures and flexarm.report.
set(FLEXARM_PYTHON_SUBPACKAGES figures report)
file(GLOB FLEXARM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexarm/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/flexarm/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/flexarm/py.typed)
set(FLEXARM_PYTHON_COPIES)
foreach(subfolder "" ${FLEXARM_PYTHON_SUBPACKAGES})
  if(subfolder STREQUAL "")
    set(sources ${FLEXARM_PYTHON_SOURCES})
    set(prefix "")
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexarm/${subfolder}/*.py)
    set(prefix "${subfolder}/")
    install(FILES ${sources} DESTINATION ${FLEXARM_PYTHON_INSTALL_DIR}/flexarm/${subfolder})
  endif()
  foreach(source ${sources})
    get_filename_component(name ${source} NAME)
    set(copy ${FLEXARM_PYTHON_PACKAGE_DIR}/${prefix}${name})
    add_custom_command(OUTPUT ${copy}
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${copy}
                       DEPENDS ${source}
                       COMMENT "Copying flexarm/${prefix}${name}")
    list(APPEND FLEXARM_PYTHON_COPIES ${copy})
  endforeach()
endforeach()
add_custom_target(flexarm_python_package ALL DEPENDS ${FLEXARM_PYTHON_COPIES})
add_dependencies(_flexarm flexarm_python_package)

install(TARGETS _flexarm LIBRARY DESTINATION ${FLEXARM_PYTHON_INSTALL_DIR}/flexarm)
install(FILES ${FLEXARM_PYTHON_SOURCES} DESTINATION ${FLEXARM_PYTHON_INSTALL_DIR}/flexarm)
