# install_layout_test: `cmake --install BUILD --prefix PREFIX` (cmake -P; -DBUILD= -DPREFIX=) and
# checks what a package ships: binaries, configuration, the unit naming the installed paths.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(missing "")
foreach(f bin/linsd bin/lins-listen etc/linsd/vlp16_mti.yaml etc/linsd/rs16_mti.yaml
          lib/systemd/system/linsd.service share/doc/linsd/daemon.md)
  if(NOT EXISTS "${PREFIX}/${f}")
    list(APPEND missing "${f}")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "not installed below ${PREFIX}: ${missing}")
endif()
file(READ "${PREFIX}/lib/systemd/system/linsd.service" unit)
foreach(line "ExecStart=${PREFIX}/bin/linsd run -c ${PREFIX}/etc/linsd/vlp16_mti.yaml"
             "ExecStartPre=${PREFIX}/bin/linsd --check-config ${PREFIX}/etc/linsd/vlp16_mti.yaml")
  string(FIND "${unit}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "linsd.service lacks '${line}'")
  endif()
endforeach()
file(REMOVE_RECURSE "${PREFIX}")
message(STATUS "install layout ok")
