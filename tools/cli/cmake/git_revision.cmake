# Writes OUT (a header defining DYNOBS_GIT_REVISION) from `git describe` of SRC, run at every
# build; OUT is left untouched when the revision did not change, so nothing recompiles then.
# Outside a git checkout the revision is "unknown".
cmake_minimum_required(VERSION 3.25)
execute_process(
  COMMAND git -C ${SRC} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE revision
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown")
endif()
set(text "#define DYNOBS_GIT_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
