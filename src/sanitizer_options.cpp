// The sanitizer runtime's defaults, compiled into every executable of the sanitizer build
// (MARIONETTE_SANITIZE, what ./dev test builds); ASAN_OPTIONS from the environment still wins.
//
// intercept_tls_get_addr=0: up to GCC 13, libasan's __tls_get_addr interceptor takes a dynamic
// TLS block that malloc placed 16 bytes past a page boundary for one with glibc 2.19's header,
// and records the two words before it as the block's range (google/sanitizers#1322). At exit
// LeakSanitizer scans that range and its tracer crashes ("Tracer caught signal 11 ...
// LeakSanitizer has encountered a fatal error", exit status 1). Mesa's libraries use dynamic TLS,
// so `marionette render` crashed so at every run for one build and input (a checkout under
// /check/work/main, arm2 given by its path) and never for others. Without the interceptor the
// leak check still scans every thread's stack and static TLS, from which glibc's dynamic TLS
// blocks (ordinary heap blocks) are reached; tests/reliability/leak_check_test.cpp checks that
// the flag is in effect and that a leak is still found.
extern "C" __attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "intercept_tls_get_addr=0";
}
