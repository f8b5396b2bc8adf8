# ctest generated_docs: each generated reference in docs/ equals what the built
# capsim prints now. Run with -DCAPSIM=<binary> -DSOURCE_DIR=<repository>.
foreach(pair "config-doc;config.md" "file-format-doc;file-format.md")
  list(GET pair 0 command)
  list(GET pair 1 doc)
  execute_process(COMMAND ${CAPSIM} ${command} OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "capsim ${command} failed (exit ${rc})")
  endif()
  file(READ ${SOURCE_DIR}/docs/${doc} committed)
  if(NOT generated STREQUAL committed)
    message(FATAL_ERROR "docs/${doc} is not what `capsim ${command}` prints: regenerate it with "
                        "`build/capsim ${command} > docs/${doc}` and commit it")
  endif()
  message(STATUS "docs/${doc}: up to date")
endforeach()
