# The accuracy bench's regression guard (issue 13): the `ci` drive list (4 drives x 30 s: an open
# yard, a forest on slopes, a config extrinsic off by 1-1.5 deg / 5 cm, a start in motion) through
# tools/bench-accuracy.sh, each figure against its bound in tools/bench-accuracy/ci-bounds.txt
# (derived from the measured distribution; see docs/accuracy.md). The full bench (dev and check
# sets, 66 drives x 60 s) is a benchmark: bash tools/bench-accuracy.sh.
if(LINS_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME accuracy.ci_subset
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/bench_accuracy.py --set ci
                   --build ${CMAKE_BINARY_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work
                   --bounds ${PROJECT_SOURCE_DIR}/tools/bench-accuracy/ci-bounds.txt
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(accuracy.ci_subset PROPERTIES TIMEOUT 900)
endif()
