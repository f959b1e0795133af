# ctest install_consumer: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DSCRATCH=... -P run.cmake
file(REMOVE_RECURSE ${SCRATCH})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "install_consumer: '${ARGN}' failed (${code}):\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${SCRATCH}/prefix)
step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/oracle_tests/install_consumer -B ${SCRATCH}/build
     -DCMAKE_PREFIX_PATH=${SCRATCH}/prefix -DCMAKE_BUILD_TYPE=Release)
step(${CMAKE_COMMAND} --build ${SCRATCH}/build)
step(${SCRATCH}/build/consumer ${SOURCE_DIR}/fixtures/curves/dumbbell-neck-source.curve.json
     ${SOURCE_DIR}/fixtures/curves/dumbbell-neck-source.expected.json)
