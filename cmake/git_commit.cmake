# Writes OUT, a header defining SPHCONV_GIT_COMMIT as `git rev-parse HEAD` of
# SOURCE_DIR ("unknown" outside a checkout), and touches it only when the
# commit changed.  Run at configure time and again by every build
# (the target sphconv_git_commit), so that a binary rebuilt after a new
# commit names that commit, not the one of the last configure; a build that
# sees no new commit recompiles nothing.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT commit)
  set(commit "unknown")
endif()
file(WRITE "${OUT}.tmp" "#define SPHCONV_GIT_COMMIT \"${commit}\"\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
