# The Debian packages, by CPack from this build (`cpack -G DEB` in the build directory):
#
#   quatcalc_VERSION_ARCH.deb        the binary, quatcalc(1), the bash, zsh and fish completion
#                                    scripts, the examples under /usr/share/doc/quatcalc; its
#                                    Depends computed by dpkg-shlibdeps from the binary's libraries
#   quatcalc-jupyter_VERSION_all.deb the Jupyter kernel (python3 module quatcalc_kernel, the
#                                    quatcalc-kernel command, the kernel spec pointing at
#                                    /usr/bin/quatcalc), apart so that the calculator does not pull
#                                    in Jupyter
#
# The version is project(VERSION). The documentation Debian requires (copyright, changelog.gz)
# and the gzipped manual pages are made at build time into ${PROJECT_BINARY_DIR}/packaging;
# tests/package builds both packages, runs lintian on them and installs them with dpkg.
#
# lintian 2.116 (Debian 12) reports no error and no warning on either package. Below warnings, at
# info level (lintian -I), it notes for quatcalc hardening-no-bindnow and
# hardening-no-fortify-functions (the Release build is not compiled with dpkg-buildflags'
# hardening flags; that is the project's compile options' call, not the package's) and, pedantic,
# binary-has-unneeded-section .comment.

set(QUATCALC_MAINTAINER "quatcalc developers <quatcalc@example.org>" CACHE STRING
    "The Maintainer field of the Debian packages")

# The copyright file: ours, then the notices of the header-only libraries compiled into the
# binary, read from Debian's copyright files at build time (they are not retyped here).
set(quatcalc_pkg_dir ${PROJECT_BINARY_DIR}/packaging)
configure_file(${CMAKE_CURRENT_LIST_DIR}/copyright.in ${quatcalc_pkg_dir}/copyright.head @ONLY)
configure_file(${CMAKE_CURRENT_LIST_DIR}/changelog.in ${quatcalc_pkg_dir}/changelog @ONLY)
set(quatcalc_embedded_copyrights /usr/share/doc/libeigen3-dev/copyright /usr/share/doc/libcli11-dev/copyright)
add_custom_command(
  OUTPUT ${quatcalc_pkg_dir}/copyright
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/make-copyright.sh ${quatcalc_pkg_dir}/copyright ${quatcalc_pkg_dir}/copyright.head
          ${quatcalc_embedded_copyrights}
  DEPENDS ${CMAKE_CURRENT_LIST_DIR}/make-copyright.sh ${quatcalc_pkg_dir}/copyright.head ${quatcalc_embedded_copyrights}
  VERBATIM)
# gzip -n: no name or time stamp inside, so the package is the same from build to build
add_custom_command(OUTPUT ${quatcalc_pkg_dir}/changelog.gz
                   COMMAND gzip -9nc ${quatcalc_pkg_dir}/changelog > ${quatcalc_pkg_dir}/changelog.gz
                   DEPENDS ${quatcalc_pkg_dir}/changelog)
set(quatcalc_man_gz)
foreach(page ${PROJECT_SOURCE_DIR}/man/quatcalc.1 ${PROJECT_SOURCE_DIR}/kernel/quatcalc-kernel.1)
  get_filename_component(name ${page} NAME)
  add_custom_command(OUTPUT ${quatcalc_pkg_dir}/${name}.gz
                     COMMAND gzip -9nc ${page} > ${quatcalc_pkg_dir}/${name}.gz
                     DEPENDS ${page})
  list(APPEND quatcalc_man_gz ${quatcalc_pkg_dir}/${name}.gz)
endforeach()
add_custom_target(quatcalc_package_files ALL
                  DEPENDS ${quatcalc_pkg_dir}/copyright ${quatcalc_pkg_dir}/changelog.gz ${quatcalc_man_gz})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME quatcalc)
set(CPACK_PACKAGE_VENDOR "the quatcalc developers")
set(CPACK_PACKAGE_CONTACT "${QUATCALC_MAINTAINER}")
# installed under DESTDIR with the final prefix, so that the kernel spec names /usr/bin/quatcalc
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL quatcalc jupyter)
# An install rule of a component that no package takes (one made before the top-level
# CMAKE_INSTALL_DEFAULT_COMPONENT_NAME, in a subdirectory, lands in "Unspecified") would be left
# out of the packages without a word: stop here instead.
get_cmake_property(quatcalc_components COMPONENTS)
list(REMOVE_ITEM quatcalc_components ${CPACK_COMPONENTS_ALL})
if(quatcalc_components)
  message(FATAL_ERROR "quatcalc: install rules of component(s) ${quatcalc_components} go into no Debian package; "
                      "give them COMPONENT quatcalc (or jupyter)")
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION math)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

set(CPACK_DEBIAN_QUATCALC_PACKAGE_NAME quatcalc)
set(CPACK_DEBIAN_QUATCALC_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_QUATCALC_DESCRIPTION
    "exact calculator for quaternions and dual quaternions
quatcalc evaluates statements about scalars, vectors, quaternions and
dual quaternions with exact real algebraic numbers, and prints results
the way the lecture it follows writes them: 1/sqrt(2), (1+sqrt(5))/4,
3pi/4. Where no closed form is cheap it computes with proven decimals,
every printed digit correct. It has an interactive session with
completion and history, scripts with diagnostics that point at the
error, and JSON output.")

set(CPACK_DEBIAN_JUPYTER_PACKAGE_NAME quatcalc-jupyter)
set(CPACK_DEBIAN_JUPYTER_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_JUPYTER_PACKAGE_SECTION math)
set(CPACK_DEBIAN_JUPYTER_PACKAGE_DEPENDS
    "quatcalc (= ${PROJECT_VERSION}), python3:any, python3-ipykernel, python3-jupyter-client")
set(CPACK_DEBIAN_JUPYTER_DESCRIPTION
    "Jupyter kernel for quatcalc
The quatcalc kernel runs one quatcalc process per notebook, so variables live
from cell to cell, and shows each value as text and as LaTeX, and errors with
the line and a caret. It completes names and shows help on Tab and Shift-Tab.")

include(CPack)
