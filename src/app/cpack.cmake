# CPack: a Debian package of linsd (binary, configuration, systemd unit, the lins-* tools) and
# its linsd-dbgsym package. tools/build-deb.sh [amd64|arm64] OUTDIR builds both from a Release
# build (docs/packaging.md); `cpack -G DEB` in any build directory works too. postinst creates
# the unprivileged linsd user.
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
# The installed ELF files are split: CPack copies each one's debug sections (objcopy
# --only-keep-debug) to linsd-dbgsym as /usr/lib/debug/.build-id/NN/REST.debug, keyed by the
# file's GNU build-id, and strips the file in linsd (objcopy --strip-unneeded, plus a
# .gnu_debuglink). The binutils are the toolchain's (aarch64-linux-gnu-objcopy when cross-building).
set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
set(CPACK_OBJCOPY_EXECUTABLE "${CMAKE_OBJCOPY}")
set(CPACK_READELF_EXECUTABLE "${CMAKE_READELF}")
# The Debian architecture of the target, not of the build machine (dpkg --print-architecture,
# CPack's default, says amd64 when cross-building for arm64).
if(CMAKE_CROSSCOMPILING)
  execute_process(COMMAND dpkg-architecture -t "${CMAKE_LIBRARY_ARCHITECTURE}" -qDEB_HOST_ARCH
                  OUTPUT_VARIABLE CPACK_DEBIAN_PACKAGE_ARCHITECTURE OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET COMMAND_ERROR_IS_FATAL ANY)
endif()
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
