// Runs a shell command for tests, capturing its exit status, stdout and stderr.
#pragma once

#include <string>

namespace marionette::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `command` with /bin/sh; stdout and stderr are captured separately.
CommandResult run_command(const std::string& command);

// The marionette executable under test (from the MARIONETTE_EXE compile definition).
std::string marionette_exe();

// Directory of the bundled models and of test data.
std::string models_dir();
std::string test_data_dir();

// A fresh empty directory for one test's files.
std::string make_temp_dir(const std::string& tag);

}  // namespace marionette::test
