# Writes the current git commit (with "-dirty" for uncommitted changes) into
# a source file, at every build, but touches it only when it changed: outputs
# always record the commit of the code that actually ran.
set(commit "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SRC_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse HEAD WORKING_DIRECTORY "${SRC_DIR}"
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND head)
    set(commit "${head}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no WORKING_DIRECTORY "${SRC_DIR}"
                    OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(dirty)
      set(commit "${commit}-dirty")
    endif()
  endif()
endif()
set(text "// Generated at build time by cmake/GitCommit.cmake.\n#include \"gouge/version.hpp\"\nconst char* gouge::git_commit() { return \"${commit}\"; }\n")
if(EXISTS "${DST}")
  file(READ "${DST}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${DST}" "${text}")
endif()
