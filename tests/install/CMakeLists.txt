# SPDX-License-Identifier: BSD-3-Clause
# The installed program, library and Debian package (issue #12, docs/design.md §1,
# "Installed files"): each test installs this build into a prefix of its own under /tmp,
# outside the build tree, or packs it with CPack. They read what the build made, so
# they run after `cmake --build`; one at a time, as `cmake --install` writes the build
# tree's install_manifest.txt. `ctest -L install` runs them.
add_test(NAME "install: the man page renders and names every subcommand"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_man.sh ${PROJECT_BINARY_DIR} ${CMAKE_INSTALL_BINDIR}
          ${CMAKE_INSTALL_MANDIR})
add_test(NAME "install: the example builds against libquartic and matches params"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_library.sh ${PROJECT_BINARY_DIR} ${CMAKE_INSTALL_BINDIR}
          ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_LIBDIR} ${CMAKE_INSTALL_DOCDIR})
# The command and the Python module run a 3D experiment into an MP4, and the packages hold
# both modules (labels 3d, mp4).
if(quartic_render3d_gl_BUILT AND quartic_video_mp4_BUILT)
  add_test(NAME "install: the Debian packages' fields, files and lintian, reproducibly"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
            ${CMAKE_INSTALL_BINDIR} ${QUARTIC_INSTALL_MODULEDIR} ${QUARTIC_INSTALL_DATADIR}
            ${CMAKE_INSTALL_MANDIR} ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_LIBDIR})
  set_tests_properties("install: the Debian packages' fields, files and lintian, reproducibly"
                       PROPERTIES LABELS "install;3d;mp4" RESOURCE_LOCK build_tree_install
                       TIMEOUT 900)
  add_test(NAME "install: the installed command runs from another directory"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_command.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${PROJECT_VERSION} ${CMAKE_INSTALL_BINDIR} ${QUARTIC_INSTALL_MODULEDIR})
  set_tests_properties("install: the installed command runs from another directory" PROPERTIES
                       LABELS "install;3d;mp4" RESOURCE_LOCK build_tree_install TIMEOUT 600)
  # Installs the four packages system-wide with apt, uses them and purges them (as root only).
  add_test(NAME "install: apt installs the four Debian packages, each works, purge leaves nothing"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_apt.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
            ${PROJECT_SOURCE_DIR})
  set_tests_properties("install: apt installs the four Debian packages, each works, purge leaves nothing"
                       PROPERTIES LABELS "install;3d;mp4"
                       RESOURCE_LOCK "build_tree_install;system_packages" TIMEOUT 900)
endif()
if(QUARTIC_PYTHON_MODULE AND quartic_render3d_gl_BUILT AND quartic_video_mp4_BUILT)
  add_test(NAME "install: the installed Python module runs a 3D experiment"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_python.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${QUARTIC_PYTHON} ${QUARTIC_PYTHON_INSTALL_DIR} ${QUARTIC_INSTALL_MODULEDIR}
            ${CMAKE_INSTALL_BINDIR})
  set_tests_properties("install: the installed Python module runs a 3D experiment" PROPERTIES
                       LABELS "install;3d;mp4" RESOURCE_LOCK build_tree_install TIMEOUT 600)
endif()
set_tests_properties(
  "install: the man page renders and names every subcommand"
  "install: the example builds against libquartic and matches params"
  PROPERTIES LABELS install RESOURCE_LOCK build_tree_install TIMEOUT 600)
