# package_test: packages this build with CPack (tools/build-deb.sh --no-build, into this build
# folder; installs nothing) and inspects linsd and linsd-dbgsym with tools/check-deb.sh: fields,
# files, stripped programs, matching build-ids. Needs a build with debug information (the
# dbgsym package carries it), so only -g builds register it; sanitizer builds do not.
string(TOUPPER "${CMAKE_BUILD_TYPE}" lins_config)
set(lins_flags " ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${lins_config}} ")
find_program(LINS_DPKG_DEB dpkg-deb)
if(LINS_BUILD_TESTS AND LINS_DPKG_DEB AND lins_flags MATCHES " -g " AND LINS_SANITIZE STREQUAL "")
  execute_process(COMMAND dpkg-architecture -t "${CMAKE_LIBRARY_ARCHITECTURE}" -qDEB_HOST_ARCH
                  OUTPUT_VARIABLE lins_deb_arch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  add_test(NAME package_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
                   ${lins_deb_arch} ${CMAKE_CURRENT_BINARY_DIR}/debs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(package_test PROPERTIES LABELS packaging TIMEOUT 600)
endif()
