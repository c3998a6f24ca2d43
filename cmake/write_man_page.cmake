# cmake -DPROGRAM=build/bin/skinlab-cli -DOUT=build/share/man/man1/skinlab-cli.1 -P write_man_page.cmake:
# the program's manual page (PROGRAM --man) into OUT, or the build fails with its message.
# The page is the program's output, not a test of it: in a sanitized build (make asan) a
# leak report at its exit must not fail the build; make test-asan tests the programs.
set(ENV{ASAN_OPTIONS} "detect_leaks=0")
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
execute_process(COMMAND ${PROGRAM} --man OUTPUT_FILE ${OUT}.part ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUT}.part)
  message(FATAL_ERROR "${PROGRAM} --man failed (${rc}): ${err}")
endif()
file(RENAME ${OUT}.part ${OUT})
