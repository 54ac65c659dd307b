# libFuzzer targets, one per line of targets.def (see cmake/Fuzz.cmake for how to configure them,
# fuzz/run.sh for how to run one). `marionette_fuzzers` builds them all.
marionette_add_fuzz_checks()
add_custom_target(marionette_fuzzers)
file(STRINGS targets.def _lines REGEX "^MARIONETTE_FUZZ_TARGET\\(")
foreach(_line ${_lines})
  string(REGEX REPLACE "^MARIONETTE_FUZZ_TARGET\\(([A-Za-z0-9_]+),.*" "\\1" _name "${_line}")
  add_executable(fuzz_${_name} fuzz_entry.cpp)
  target_compile_definitions(fuzz_${_name} PRIVATE MARIONETTE_FUZZ_TARGET_NAME="${_name}")
  target_link_libraries(fuzz_${_name} PRIVATE marionette_fuzz_checks marionette_warnings)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(marionette_fuzzers fuzz_${_name})
endforeach()
