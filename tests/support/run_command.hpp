// Runs a shell command for tests, capturing its exit status, stdout and stderr.
#pragma once

#include <string>

namespace marionette::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// What LeakSanitizer prints when its stop-the-world tracer crashes at a process's exit: the
// leak check did not run, and the exit status (1) is the sanitizer's, not the command's. It
// happens now and then on this VM (CI saw three such runs in a row), never when run alone; a
// known fault of the runtime (github.com/google/sanitizers/issues/1353).
inline constexpr const char* kLeakCheckerCrash = "LeakSanitizer has encountered a fatal error";
inline constexpr int kLeakCheckerAttempts = 3;

// True when `r` is such a run.
bool leak_checker_crashed(const CommandResult& r);

// Runs `command` with /bin/sh; stdout and stderr are captured separately. A run whose leak
// checker crashed is run again, up to kLeakCheckerAttempts in all, each retry said on stderr;
// the last run is returned, so a checker that always crashes still fails the test.
CommandResult run_command(const std::string& command);

// The marionette executable under test (from the MARIONETTE_EXE compile definition).
std::string marionette_exe();

// Directory of the bundled models and of test data.
std::string models_dir();
std::string test_data_dir();

// A fresh empty directory for one test's files.
std::string make_temp_dir(const std::string& tag);

}  // namespace marionette::test
