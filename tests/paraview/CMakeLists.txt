# ParaView reads the XDMF time series: a short run, then pvbatch on particles.xmf. CI
# installs paraview and python3-paraview (.ci/packages.txt); without pvbatch at configure
# time the test reports SKIP (exit 77) instead of failing.
find_program(MPSFLUME_PVBATCH pvbatch)
if(NOT MPSFLUME_PVBATCH)
  message(STATUS "pvbatch not found: the ParaView XDMF test will be skipped")
  set(MPSFLUME_PVBATCH_ARG "")
else()
  set(MPSFLUME_PVBATCH_ARG ${MPSFLUME_PVBATCH})
endif()
add_test(NAME paraview_reads_xdmf_time_series
         COMMAND ${MPSFLUME_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_check.py --exe ${MPSFLUME_EXE}
                 --mpiexec ${MPIEXEC_EXECUTABLE} --np 2 --workdir ${CMAKE_CURRENT_BINARY_DIR}/work
                 "--pvbatch=${MPSFLUME_PVBATCH_ARG}")
set_tests_properties(paraview_reads_xdmf_time_series PROPERTIES ENVIRONMENT "${MPSFLUME_TEST_ENV}" TIMEOUT 300
                     PROCESSORS 2 SKIP_RETURN_CODE 77 LABELS "validation;paraview")
