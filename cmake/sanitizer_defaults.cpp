// sanitizer_defaults.cpp — options the sanitizer runtimes read at start-up, linked into every
// executable of a sanitizer build (viper_set_warnings, cmake/ViperWarnings.cmake) so that the
// tests and `viper` behave the same under ctest, a shell or a debugger.
//
// Only third-party allocations that live for the whole process are suppressed: the OpenCL ICD
// loader and PoCL (with its LLVM) keep global state they never free. viper's own code is never
// suppressed. Without a sanitizer these functions are simply never called.

extern "C" {

const char* __lsan_default_suppressions() {
    return "leak:libOpenCL.so\n"
           "leak:libpocl.so\n"
           "leak:libpocl-devices\n"
           "leak:libLLVM\n"
           "leak:libclang-cpp\n"
           "leak:libhwloc\n"
           // PocketSphinx 5prealpha's JSGF compiler and search leak per decoder (docs/speech.md).
           "leak:libsphinxbase\n"
           "leak:libpocketsphinx\n";
}

// LeakSanitizer's check at exit crashed ("Tracer caught signal 11") in the SPH and sink tests on
// AMD EPYC (PoCL's pthread-haswell device, GCC 12's runtime): it followed a stale dynamic-TLS
// range ("DTLS 7 at 0x986-0x800001a88") that a library loaded at run time left behind. Not
// intercepting __tls_get_addr leaves dynamic TLS unscanned. Only libraries loaded at run time
// (the ICD's PoCL, its LLVM and compiled kernels) have dynamic TLS; viper's code is linked into
// the executable, whose static TLS is still scanned, so viper's leaks are still found.
const char* __asan_default_options() {
    return "intercept_tls_get_addr=0";
}

const char* __ubsan_default_options() {
    return "print_stacktrace=1:halt_on_error=1";
}

}  // extern "C"
