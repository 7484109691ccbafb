# Fails when a tracked file names the folder beside the repo that held the
# project's data and docs before they moved in (issue 20): a clone must build,
# test and document itself. The needle is built from pieces so that this
# file does not match itself.
set(needle "..")
string(APPEND needle "/" "sha" "red")
string(REPLACE "." "\\." pattern "${needle}")

if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -c core.quotePath=false ls-files
                  WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE listing RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "git ls-files failed in ${SOURCE_DIR}")
  endif()
  string(REGEX REPLACE "\n$" "" listing "${listing}")
  string(REPLACE "\n" ";" files "${listing}")
else()
  # Not a git checkout (a source archive): every file but build output.
  file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*")
  list(FILTER files EXCLUDE REGEX "^(\\.git|build|out|\\.cache)/")
endif()

set(violations "")
set(count 0)
foreach(file IN LISTS files)
  set(path "${SOURCE_DIR}/${file}")
  # A file deleted but not yet committed is still listed.
  if(IS_DIRECTORY "${path}" OR NOT EXISTS "${path}")
    continue()
  endif()
  math(EXPR count "${count} + 1")
  file(STRINGS "${path}" lines REGEX "${pattern}")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    list(APPEND violations "${file}: ${line}")
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n" text)
  message(FATAL_ERROR "The repo must stand alone; these lines name ${needle} "
                      "(copy the data into tests/data/, the docs into docs/):\n${text}")
endif()
message(STATUS "No file names ${needle} (${count} files checked)")
