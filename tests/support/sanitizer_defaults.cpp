// sanitizer_defaults.cpp — options the sanitizer runtimes read at start-up, linked into every
// test executable so the tests behave the same under ctest, a shell or a debugger.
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
           "leak:libhwloc\n";
}

const char* __ubsan_default_options() {
    return "print_stacktrace=1:halt_on_error=1";
}

}  // extern "C"
