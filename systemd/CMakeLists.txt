# The systemd unit and the configuration files. The unit names installed paths, so it is
# generated at install time with the prefix in effect then (install-files.cmake): `cmake
# --install build --prefix P` and CPack (prefix /usr) get ExecStart=P/bin/linsd and the
# configuration in /etc/linsd (prefix /usr) or P/etc/linsd. The configure-time copy below is
# what the checks (systemd_security_test) read.
set(LINSD_CONFIG_FILE "" CACHE STRING
    "configuration file the linsd.service unit starts with (default: SYSCONFDIR/linsd/vlp16_mti.yaml)")
# Relative: below the install prefix (/usr/lib/systemd/system on Debian's merged /usr).
set(LINSD_UNIT_INSTALL_DIR "lib/systemd/system" CACHE STRING "where linsd.service is installed")
set(_linsd_config_file "${LINSD_CONFIG_FILE}")
set(LINSD_CONFIG_FILE_OVERRIDE "${LINSD_CONFIG_FILE}")
if(LINSD_CONFIG_FILE STREQUAL "${CMAKE_INSTALL_FULL_SYSCONFDIR}/linsd/vlp16_mti.yaml")
  set(LINSD_CONFIG_FILE_OVERRIDE "")  # the former cached default: follow the install prefix
endif()
if(NOT LINSD_CONFIG_FILE)
  set(LINSD_CONFIG_FILE "${CMAKE_INSTALL_FULL_SYSCONFDIR}/linsd/vlp16_mti.yaml")
endif()
configure_file(linsd.service.in ${CMAKE_CURRENT_BINARY_DIR}/linsd.service @ONLY)
set(LINSD_CONFIG_FILE "${_linsd_config_file}")
install(CODE "
  set(LINSD_UNIT_TEMPLATE \"${CMAKE_CURRENT_SOURCE_DIR}/linsd.service.in\")
  set(LINSD_UNIT_WORK \"${CMAKE_CURRENT_BINARY_DIR}/install\")
  set(LINSD_UNIT_INSTALL_DIR \"${LINSD_UNIT_INSTALL_DIR}\")
  set(LINSD_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
  set(LINSD_DOCDIR \"${CMAKE_INSTALL_DOCDIR}\")
  set(LINSD_CONFIG_DIR \"${PROJECT_SOURCE_DIR}/config\")
  set(LINSD_CONFIG_NAME \"vlp16_mti.yaml\")
  set(LINSD_CONFIG_FILE_OVERRIDE \"${LINSD_CONFIG_FILE_OVERRIDE}\")
  include(\"${CMAKE_CURRENT_SOURCE_DIR}/install-files.cmake\")
")
install(FILES ${PROJECT_SOURCE_DIR}/docs/daemon.md ${PROJECT_SOURCE_DIR}/docs/pose-protocol.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)

# systemd_security_test: the unit's `systemd-analyze security` exposure stays under the bound
# (1.8 measured with systemd 252; docs/reliability.md, "Security"); skipped (exit 77) without
# systemd-analyze --offline.
set(LINSD_SECURITY_BOUND "2.0" CACHE STRING "highest accepted systemd-analyze exposure of linsd.service")
if(LINS_BUILD_TESTS)
  add_test(NAME systemd_security_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-security.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/linsd.service ${LINSD_SECURITY_BOUND})
  set_tests_properties(systemd_security_test PROPERTIES SKIP_RETURN_CODE 77 LABELS reliability)
endif()

# install_layout_test: `cmake --install` into a scratch prefix ships the binaries, the
# configuration and a unit naming the installed paths (a few seconds; builds nothing).
if(LINS_BUILD_TESTS)
  add_test(NAME install_layout_test
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                   -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-layout-test
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check-install.cmake)
endif()
