# run(WHAT COMMAND...): one step of an install test; its output in `out`, a failure fatal with
# the step's name and output. Included by the scripts beside it.
function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif ()
  set(out "${out}" PARENT_SCOPE)
endfunction ()
