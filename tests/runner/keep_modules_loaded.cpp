// Preloaded into the EGL tests of sanitizer builds only (tests/runner/CMakeLists.txt). Mesa's EGL
// unloads its driver (swrast_dri.so) at eglTerminate; LeakSanitizer, which runs at exit, can then
// no longer scan the driver's globals, and reports the blocks they still hold as leaked, with
// stacks into the unmapped library (112 bytes in two 56-byte callocs on Mesa 22.3.6). With every
// module kept mapped it sees those pointers; a block that nothing points to is still reported.
extern "C" int dlclose(void* handle) {
  (void)handle;
  return 0;
}
