// LeakSanitizer suppressions for every test executable that renders PNGs (tests/app and
// tests/render; the sanitizer build, UAVPLAN_SANITIZE): OSMesa and fontconfig keep
// process-lifetime caches that LeakSanitizer would report as leaks at exit. Our own
// allocations stay checked.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libOSMesa.so\n";
}
