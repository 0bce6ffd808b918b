# Writes OUT (a header defining SOFTPAIR_GIT_COMMIT) from `git describe` at
# build time, so a binary never reports a commit older than its sources;
# "-dirty" marks a build from uncommitted changes (outside data/). Rewrites OUT only when the
# text changes, so an unchanged commit rebuilds nothing.
# Results under data/ are not sources: a sweep writing its runs there while
# the next build is made must not mark that build dirty.
execute_process(COMMAND git describe --always --abbrev=12
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
  set(commit "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no -- . ":(exclude)data"
    WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    set(commit "${commit}-dirty")
  endif()
endif()
set(text "#pragma once\n#define SOFTPAIR_GIT_COMMIT \"${commit}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
