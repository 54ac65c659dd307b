# ASan + UBSan for every target when MARIONETTE_SANITIZE is on (CI builds with it).
if(MARIONETTE_SANITIZE)
  set(_mn_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_mn_san})
  add_link_options(${_mn_san})
  # the runtime's defaults (src/sanitizer_options.cpp), linked into every target made after this
  add_library(marionette_sanitizer_options OBJECT ${PROJECT_SOURCE_DIR}/src/sanitizer_options.cpp)
  link_libraries(marionette_sanitizer_options)
  message(STATUS "marionette: building with AddressSanitizer and UndefinedBehaviorSanitizer")
endif()
