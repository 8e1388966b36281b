# Writes the code version (git describe) into OUT, touching the file only when it changes so an
# unchanged tree does not rebuild anything.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE version ERROR_QUIET
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR version STREQUAL "")
  set(version "unknown")
endif()
set(content "// Generated at build time.\nnamespace optionher { extern const char* const kCodeVersion; const char* const kCodeVersion = \"${version}\"; }\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUT} "${content}")
endif()
