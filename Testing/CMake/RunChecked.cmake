# cmake -DCOMMAND=<program^^arg^^...> -DMATCH=<regex^^...> -P RunChecked.cmake
# Runs a smoke test's program: it fails unless the program exits 0 and its standard output
# matches every MATCH. A PASS_REGULAR_EXPRESSION alone would pass a program that printed
# the expected line and then crashed or returned an error.
string(REPLACE "^^" ";" command "${COMMAND}")
string(REPLACE "^^" ";" patterns "${MATCH}")
execute_process(
  COMMAND ${command}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
message(STATUS "${command}\n-- stdout:\n${out}-- stderr:\n${err}-- exit: ${status}")
if (NOT status EQUAL 0)
  message(FATAL_ERROR "expected exit 0, got ${status}")
endif ()
foreach (pattern IN LISTS patterns)
  if (NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "stdout does not match '${pattern}'")
  endif ()
endforeach ()
