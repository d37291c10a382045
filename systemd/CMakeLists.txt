# The systemd unit, generated with the install prefix (ExecStart path) and installed with
# `cmake --install`.
set(LINSD_CONFIG_FILE "${CMAKE_INSTALL_FULL_SYSCONFDIR}/linsd/vlp16_mti.yaml" CACHE STRING
    "configuration file the linsd.service unit starts with")
# Relative, so `cmake --install --prefix` and CPack relocate it (/usr/lib/systemd/system on
# Debian's merged /usr for prefix /usr).
set(LINSD_UNIT_INSTALL_DIR "lib/systemd/system" CACHE STRING "where linsd.service is installed")
configure_file(linsd.service.in ${CMAKE_CURRENT_BINARY_DIR}/linsd.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/linsd.service DESTINATION ${LINSD_UNIT_INSTALL_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/daemon.md ${PROJECT_SOURCE_DIR}/docs/pose-protocol.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)
