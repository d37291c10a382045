# Runs at install time (install(SCRIPT)), so the paths follow the prefix in effect then:
# `cmake --install build --prefix P` and CPack (P = /usr) get a unit naming P/bin/linsd.
# Installs linsd.service and the configuration files into the system configuration directory:
# /etc for the prefix /usr (Debian policy; a package's conffiles), P/etc otherwise.
# Set by the caller: LINSD_UNIT_TEMPLATE, LINSD_UNIT_WORK, LINSD_UNIT_INSTALL_DIR, LINSD_BINDIR,
# LINSD_DOCDIR, LINSD_CONFIG_DIR (source), LINSD_CONFIG_NAME, LINSD_CONFIG_FILE_OVERRIDE.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr" OR CMAKE_INSTALL_PREFIX STREQUAL "/")
  set(linsd_sysconfdir "/etc")
else()
  set(linsd_sysconfdir "${CMAKE_INSTALL_PREFIX}/etc")
endif()
set(CMAKE_INSTALL_FULL_BINDIR "${CMAKE_INSTALL_PREFIX}/${LINSD_BINDIR}")
set(CMAKE_INSTALL_FULL_DOCDIR "${CMAKE_INSTALL_PREFIX}/${LINSD_DOCDIR}")
if(LINSD_CONFIG_FILE_OVERRIDE)
  set(LINSD_CONFIG_FILE "${LINSD_CONFIG_FILE_OVERRIDE}")
else()
  set(LINSD_CONFIG_FILE "${linsd_sysconfdir}/linsd/${LINSD_CONFIG_NAME}")
endif()
# One work folder per destination: CPack (package_test) and install_layout_test may install
# from the same build at the same time, each with its own unit.
string(MD5 linsd_destination "$ENV{DESTDIR}|${CMAKE_INSTALL_PREFIX}")
set(LINSD_UNIT_WORK "${LINSD_UNIT_WORK}/${linsd_destination}")
configure_file("${LINSD_UNIT_TEMPLATE}" "${LINSD_UNIT_WORK}/linsd.service" @ONLY)
if(IS_ABSOLUTE "${LINSD_UNIT_INSTALL_DIR}")
  set(unit_dir "${LINSD_UNIT_INSTALL_DIR}")
else()
  set(unit_dir "${CMAKE_INSTALL_PREFIX}/${LINSD_UNIT_INSTALL_DIR}")
endif()
file(INSTALL "${LINSD_UNIT_WORK}/linsd.service" DESTINATION "${unit_dir}")
file(GLOB linsd_configs "${LINSD_CONFIG_DIR}/*.yaml")
file(INSTALL ${linsd_configs} DESTINATION "${linsd_sysconfdir}/linsd")
