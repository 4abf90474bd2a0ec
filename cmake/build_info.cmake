# Regenerates build_info.hpp at every build (not only at configure time), so the
# commit stamped into results is the one the binary was built from. Rewrites the
# header only when its content changes, so an unchanged commit triggers no rebuild.
# Inputs (-D): SOURCE_DIR, TEMPLATE, OUTPUT, CMAKE_CXX_COMPILER_ID, CMAKE_CXX_COMPILER_VERSION,
# FBVV_CXX_FLAGS, CMAKE_BUILD_TYPE, PROJECT_VERSION.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE FBVV_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE FBVV_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FBVV_GIT_COMMIT)
  set(FBVV_GIT_COMMIT "unknown")
elseif(FBVV_GIT_DIRTY)
  set(FBVV_GIT_COMMIT "${FBVV_GIT_COMMIT}-dirty")
endif()
configure_file(${TEMPLATE} ${OUTPUT}.tmp @ONLY)
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
