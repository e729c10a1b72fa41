# Writes the generated source holding the git commit (BuildCommit(),
# sim/build_info.h). Run at every build (the herdbench_build_info target),
# not at configure time, so a commit followed by a plain rebuild labels
# results with the new commit. The file is rewritten only when its text
# changes, so an unchanged commit recompiles nothing.
#
# Inputs: SOURCE_DIR (the checkout), TEMPLATE (sim/build_info.cc.in),
# OUTPUT (the generated .cc), VERSION (the project version), COMPILER (its
# id and version), BUILD_TYPE.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE HERDBENCH_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HERDBENCH_GIT_COMMIT)
  set(HERDBENCH_GIT_COMMIT "unknown")
else()
  # Results name the commit they were measured at; say so when tracked files
  # differ from it.
  execute_process(COMMAND git status --porcelain --untracked-files=no
                  WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE _changes
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_changes)
    string(APPEND HERDBENCH_GIT_COMMIT "-dirty")
  endif()
endif()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE "no build type")
endif()
# configure_file leaves OUTPUT untouched when the text is unchanged.
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
