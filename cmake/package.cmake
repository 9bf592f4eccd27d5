# SPDX-License-Identifier: BSD-3-Clause
# The Debian packages (`make package`, CPack's DEB generator; docs/design.md §1, "The Debian
# packages"): one package per install component, split as Debian splits a library and its
# program. libquartic0 holds the shared library, libquartic-dev its headers, CMake package,
# pkg-config file and the .so link, python3-quartic the module, and quartic-report the
# command with everything else. Each gets its copyright file, Debian changelog and the
# upstream one; the library the ldconfig trigger and its shlibs file. Depends come from
# dpkg-shlibdeps over each package's ELF files (the dlopened modules' libOSMesa and libav*
# included), plus what no ELF file links (the paper style's font, numpy).
set(QUARTIC_DEB_MAINTAINER "quartic-report maintainers <quartic-report@example.org>"
    CACHE STRING "The Maintainer of the Debian packages (name <address>)")
set(QUARTIC_DEB_RELEASE 1 CACHE STRING "The Debian revision of the packages")

set(deb_packages libquartic0 libquartic-dev quartic-report)
if(QUARTIC_PYTHON_MODULE)
  list(APPEND deb_packages python3-quartic)
endif()

# The files every package carries, in /usr/share/doc/PACKAGE/ (and the lintian overrides
# of those that have any); installed into the packages only (EXCLUDE_FROM_ALL: CPack names
# each component, `cmake --install` without --component leaves them out).
set(deb_dir ${PROJECT_SOURCE_DIR}/packaging/debian)
set(deb_build ${PROJECT_BINARY_DIR}/debian)
configure_file(${deb_dir}/changelog.in ${deb_build}/changelog.Debian @ONLY)
configure_file(CHANGELOG.md ${deb_build}/changelog COPYONLY)
# gzip -9n: no name or time in the header, the same bytes on every configure.
execute_process(COMMAND gzip -9nkf changelog.Debian changelog WORKING_DIRECTORY ${deb_build}
                COMMAND_ERROR_IS_FATAL ANY)
foreach(pkg IN LISTS deb_packages)
  install(FILES ${deb_dir}/copyright ${deb_build}/changelog.Debian.gz ${deb_build}/changelog.gz
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${pkg} COMPONENT ${pkg} EXCLUDE_FROM_ALL)
  # The overrides every package shares, then its own (packaging/debian/PACKAGE.lintian-overrides).
  file(READ ${deb_dir}/lintian-overrides overrides)
  if(EXISTS ${deb_dir}/${pkg}.lintian-overrides)
    file(READ ${deb_dir}/${pkg}.lintian-overrides own)
    string(APPEND overrides "${own}")
  endif()
  string(REPLACE "PACKAGE" "${pkg}" overrides "${overrides}")
  file(WRITE ${deb_build}/overrides/${pkg} "${overrides}")
  install(FILES ${deb_build}/overrides/${pkg}
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/lintian/overrides COMPONENT ${pkg}
          EXCLUDE_FROM_ALL)
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL ${deb_packages})
set(CPACK_PACKAGE_NAME quartic-report)
set(CPACK_PACKAGE_CONTACT "${QUARTIC_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_RELEASE ${QUARTIC_DEB_RELEASE})
set(CPACK_DEBIAN_PACKAGE_SOURCE quartic-report)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
# Control files 0644 (the triggers and shlibs files), as dpkg-deb makes them.
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(summary "spectral taxonomy of quartic systems")
set(about
    "quartic-report turns the mathematics of 'Spectral taxonomy for quartic\n"
    "systems: fundamental clock, parity, and continuum' into numbers, figures and\n"
    "reports: the exact Fourier series of every bound motion of\n"
    "U(x) = c4 x^4 + c2 x^2 beside RK4 references, and torque-free rigid-body\n"
    "rotation.\n.\n")
string(CONCAT about ${about})

# The library: its shlibs file and the ldconfig trigger, written here instead of CPack's
# (CPack's GENERATE_SHLIBS also writes postinst and postrm scripts that run ldconfig).
# CPack's dpkg-shlibdeps would do the same, so its Depends come from
# debian/package-depends.cmake, which runs dpkg-shlibdeps over the built library.
set(CPACK_DEBIAN_LIBQUARTIC0_PACKAGE_NAME libquartic0)
set(CPACK_DEBIAN_LIBQUARTIC0_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_LIBQUARTIC0_PACKAGE_SHLIBDEPS OFF)
file(WRITE ${deb_build}/shlibs
     "libquartic ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} libquartic0 (>= ${PROJECT_VERSION})\n")
configure_file(${deb_dir}/libquartic0.triggers ${deb_build}/triggers COPYONLY)
set(CPACK_DEBIAN_LIBQUARTIC0_PACKAGE_CONTROL_EXTRA ${deb_build}/shlibs ${deb_build}/triggers)
set(CPACK_DEBIAN_LIBQUARTIC0_DESCRIPTION
    "${summary} (shared library)\n${about}This package holds libquartic, the mathematics as a C++ library: spectral\nparameters, series, RK4 references and the rigid body.")

set(CPACK_DEBIAN_LIBQUARTIC-DEV_PACKAGE_NAME libquartic-dev)
set(CPACK_DEBIAN_LIBQUARTIC-DEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_LIBQUARTIC-DEV_DEPENDS libquartic0)
set(CPACK_DEBIAN_LIBQUARTIC-DEV_DESCRIPTION
    "${summary} (development files)\n${about}This package holds the headers of libquartic (C++20, the standard library\nonly), its CMake package (find_package(quartic)) and its pkg-config file.")

set(CPACK_DEBIAN_QUARTIC-REPORT_PACKAGE_NAME quartic-report)
set(CPACK_DEBIAN_QUARTIC-REPORT_PACKAGE_SECTION science)
set(CPACK_DEBIAN_QUARTIC-REPORT_PACKAGE_DEPENDS fonts-dejavu-core)
set(CPACK_DEBIAN_QUARTIC-REPORT_DESCRIPTION
    "${summary} (command)\n${about}This package holds the command quartic-report, which renders YAML\nexperiments into PNG, PDF, SVG, GIF and MP4 figures, JSON and a report,\nwithout a display, with its 3D and video modules, man page, style sheet and\nstarter experiments.")

# The module is built for this python3's ABI and imports numpy; its 3D and MP4 figures
# need the command's modules.
set(CPACK_DEBIAN_PYTHON3-QUARTIC_PACKAGE_NAME python3-quartic)
set(CPACK_DEBIAN_PYTHON3-QUARTIC_PACKAGE_SECTION python)
set(CPACK_COMPONENT_PYTHON3-QUARTIC_DEPENDS quartic-report)
set(CPACK_DEBIAN_PYTHON3-QUARTIC_PACKAGE_DEPENDS "${QUARTIC_PYTHON_DEB_DEPENDS}")
set(CPACK_DEBIAN_PYTHON3-QUARTIC_DESCRIPTION
    "${summary} (Python 3 module)\n${about}This package holds the Python 3 module quartic: the command's params,\nsolve, spacecraft and run as functions, numpy arrays in and out.")

file(GENERATE OUTPUT ${deb_build}/package-depends.cmake
     INPUT ${PROJECT_SOURCE_DIR}/cmake/package-depends.cmake.in)
set(CPACK_PROJECT_CONFIG_FILE ${deb_build}/package-depends.cmake)
include(CPack)
