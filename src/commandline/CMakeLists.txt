# commandline: what every subcommand shares: the option parser, the command record, the values
# the options take (--q, --pin, --model) and the session the window's and render's options build.
marionette_add_layer(commandline
  cli_values.cpp
  options.cpp
  session_args.cpp
)
target_compile_definitions(marionette_commandline PRIVATE
  MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
