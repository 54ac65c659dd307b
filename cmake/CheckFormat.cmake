# Fails if any C++ source under include/, src/, tests/ or bench/ is not clang-formatted.
# Usage: cmake -DCLANG_FORMAT=clang-format -DROOT=<source dir> -P CheckFormat.cmake
file(GLOB_RECURSE sources
  ${ROOT}/include/*.hpp ${ROOT}/src/*.cpp ${ROOT}/src/*.hpp ${ROOT}/src/*.h
  ${ROOT}/tests/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/bench/*.cpp ${ROOT}/bench/*.hpp)
set(bad "")
foreach(f ${sources})
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${f}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    file(RELATIVE_PATH rel ${ROOT} ${f})
    list(APPEND bad ${rel})
  endif()
endforeach()
if(bad)
  list(JOIN bad "\n  " shown)
  message(FATAL_ERROR "not clang-formatted (run: clang-format -i FILE):\n  ${shown}")
endif()
list(LENGTH sources count)
message(STATUS "${count} files are clang-formatted")
