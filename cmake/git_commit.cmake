# Writes OUT, a source file defining jamdem::git_commit(): the commit of SOURCE_DIR's checkout
# ("-dirty" when tracked files differ from it), or "unknown" outside a git checkout. Run at
# every build; OUT is rewritten only when the text changes, so nothing recompiles otherwise.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" diff-index --quiet HEAD --
                  RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    string(APPEND commit "-dirty")
  endif()
endif()
file(WRITE "${OUT}.new"
     "#include \"jamdem/version.hpp\"\n\nnamespace jamdem {\nstd::string_view git_commit() { return \"${commit}\"; }\n}\n")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
