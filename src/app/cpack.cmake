# CPack: a Debian package of linsd (binary, configuration, systemd unit, lins-listen).
# `cpack -G DEB` in the build directory; postinst creates the unprivileged linsd user.
# Installed below /usr whatever CMAKE_INSTALL_PREFIX the build has: the unit and the
# configuration paths follow at install time (systemd/install-files.cmake), the configuration
# goes to /etc/linsd and is marked as conffiles (kept on upgrade, removed on purge).
set(CPACK_PACKAGE_NAME "linsd")
set(CPACK_PACKAGE_VENDOR "linsd")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "linsd maintainers <linsd@localhost>")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
file(GLOB _linsd_configs RELATIVE "${PROJECT_SOURCE_DIR}/config" "${PROJECT_SOURCE_DIR}/config/*.yaml")
set(_linsd_conffiles "")
foreach(f IN LISTS _linsd_configs)
  string(APPEND _linsd_conffiles "/etc/linsd/${f}\n")
endforeach()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles" "${_linsd_conffiles}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    "${PROJECT_SOURCE_DIR}/systemd/debian/postinst;${PROJECT_SOURCE_DIR}/systemd/debian/prerm;${PROJECT_SOURCE_DIR}/systemd/debian/postrm;${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
