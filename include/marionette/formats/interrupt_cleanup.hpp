// What a SIGINT, SIGTERM, SIGHUP or SIGPIPE (the reader of our output gone: `marionette compare |
// head`) must not leave behind: temporary files of unfinished writes
// (file_io.hpp's AtomicFile registers its own) and the child processes writing them (the video
// encoder's ffmpeg).
//
// The first registration installs a handler for those signals, unless the process already handles
// or ignores them; it kills the registered children (SIGKILL, then waits for them), removes the
// registered files, restores the default action and raises the signal again, so the process still
// ends as the signal says (a shell sees 130 for Ctrl+C). It uses only async-signal-safe calls.
#pragma once

#include <sys/types.h>

#include <string_view>

namespace marionette {

// Room for this many registrations at once (files and children together).
inline constexpr int kMaxInterruptCleanups = 64;

// Registers a file to remove if the process is interrupted; the slot to release, or -1 when all
// slots are taken or the path is too long (the file is then only removed by its owner).
int remove_on_interrupt(std::string_view path);

// Registers a child process to kill (and reap) if the process is interrupted; the slot, or -1.
int kill_on_interrupt(pid_t child);

// Releases a slot from remove_on_interrupt or kill_on_interrupt (-1 is ignored).
void release_interrupt_cleanup(int slot);

}  // namespace marionette
