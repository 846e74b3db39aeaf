// Sanitizer options compiled into every test binary, and into smart in a sanitizer build (the
// tests spawn it; src/cli/CMakeLists.txt). A sanitizer build reads them at start; other builds
// never call them. ctest's environment cannot carry them (tests/CMakeLists.txt).
// UBSan: a stack trace with each finding (findings abort: -fno-sanitize-recover=undefined).
// LeakSanitizer: use_tls=0: LeakSanitizer 12's tracer crashed ("Tracer caught
// signal 11") scanning the dynamic TLS of the libraries OpenCV's videoio loads, depending on the
// binary's layout. Without the TLS scan, blocks that third-party libraries hold only through
// thread-local pointers are reported; they are suppressed here by library, never project code.
// tests/lsan.supp has the same list, for other sanitizer binaries run by hand
// (LSAN_OPTIONS=suppressions=tests/lsan.supp:use_tls=0).
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1"; }

extern "C" const char* __lsan_default_options() { return "use_tls=0:print_suppressions=0"; }

extern "C" const char* __lsan_default_suppressions() {
  return "leak:swrast_dri.so\n"
         "leak:libLLVM\n"
         "leak:libgallium\n"
         "leak:libsimavr.so\n"
         "leak:add_to_global_resize\n"
         "leak:_dl_map_object_deps\n"
         "leak:_dlerror_run\n"
         "leak:libglib-2.0.so\n"
         "leak:libsrt-gnutls.so\n"
         "leak:libgdal.so\n";
}
