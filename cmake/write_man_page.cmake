# cmake -DPROGRAM=build/bin/skinlab-cli -DOUT=build/share/man/man1/skinlab-cli.1 -P write_man_page.cmake:
# the program's manual page (PROGRAM --man) into OUT, or the build fails with its message.
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
execute_process(COMMAND ${PROGRAM} --man OUTPUT_FILE ${OUT}.part ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUT}.part)
  message(FATAL_ERROR "${PROGRAM} --man failed (${rc}): ${err}")
endif()
file(RENAME ${OUT}.part ${OUT})
