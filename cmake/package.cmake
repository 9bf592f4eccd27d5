# SPDX-License-Identifier: BSD-3-Clause
# The Debian package (`make package`, CPack's DEB generator): every install component in
# one package quartic-report_VERSION_ARCH.deb under /usr. Its Depends are what
# dpkg-shlibdeps finds for every ELF file installed (the command, the dlopened modules'
# libOSMesa and libav*, libquartic), plus the font the paper style names, which no ELF file
# links.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME quartic-report)
set(CPACK_PACKAGE_CONTACT "quartic-report maintainers <quartic-report@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "figures and reports of the spectral taxonomy of quartic systems, without a display")
set(CPACK_PACKAGE_DESCRIPTION
    "quartic-report turns YAML experiments into the figures (PNG, PDF, SVG, GIF, MP4), JSON
and report of 'Spectral taxonomy for quartic systems'. The package also holds libquartic,
the mathematics as a C++ library, with its headers, CMake package and pkg-config file,
and the Python module quartic (numpy arrays in and out) for Debian's python3.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS fonts-dejavu-core)
# The Python module is built for this python3's ABI and imports numpy; the command does
# without them, so they are recommended (apt installs them by default), not required.
if(QUARTIC_PYTHON_MODULE)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "${QUARTIC_PYTHON_DEB_RECOMMENDS}")
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)
