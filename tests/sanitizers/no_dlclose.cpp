// Linked into every executable of a sanitized build only (cmake/sanitizers.cmake).
//
// Mesa's GLX unloads its driver (swrast_dri.so and the libLLVM it pulls in) each time a
// render window closes its X display. LeakSanitizer checks for leaks at exit, when those
// libraries are gone: memory their globals still pointed to shows up as leaked, with frames
// in "<unknown module>" that no suppression can match. An executable's own dlclose takes
// precedence over libc's (and the sanitizer runtime's), so this no-op keeps every library
// mapped until exit: their globals stay roots for the leak check and the stacks stay
// symbolized. The process exits soon after anyway; nothing of ours calls dlclose.
extern "C" int dlclose(void*) {
  return 0;
}
