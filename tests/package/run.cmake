# ctest driver: install the build tree into a scratch prefix, then configure and build a consumer project
# against it with find_package(ezskiros).
set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${prefix}
                        -DEZS_ONTOLOGY=${ONTOLOGY} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}${err}")
endif()
foreach(exe consumer consumer_pch)
  execute_process(COMMAND ${WORK}/build/${exe} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${exe} returned ${rc}")
  endif()
endforeach()

# An installed `ezskiros demo` runs outside the source tree: the workcell, the task and the arm from the prefix.
if(EXISTS ${prefix}/bin/ezskiros AND EXISTS ${prefix}/share/ezskiros/demo/workcell.turtle)
  execute_process(COMMAND ${prefix}/bin/ezskiros demo --quiet --record ${WORK}/demo.json WORKING_DIRECTORY ${WORK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "scene ${prefix}/share/ezskiros/demo/workcell.turtle"
     OR NOT out MATCHES "task 'demo' succeeded")
    message(FATAL_ERROR "the installed demo did not run from ${prefix} (exit ${rc}):\n${out}${err}")
  endif()
endif()
