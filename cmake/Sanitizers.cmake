# ASan + UBSan for every target when MARIONETTE_SANITIZE is on (CI builds with it).
if(MARIONETTE_SANITIZE)
  set(_mn_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_mn_san})
  add_link_options(${_mn_san})
  message(STATUS "marionette: building with AddressSanitizer and UndefinedBehaviorSanitizer")
endif()
