# marionette_warnings: the warning set every Marionette target compiles with.
add_library(marionette_warnings INTERFACE)
target_compile_options(marionette_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(MARIONETTE_WERROR)
  target_compile_options(marionette_warnings INTERFACE -Werror)
endif()
