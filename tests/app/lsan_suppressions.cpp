// LeakSanitizer suppressions for every tests/app executable (the sanitizer build,
// UAVPLAN_SANITIZE): the commands render PNGs, and OSMesa and fontconfig keep process-lifetime
// caches that LeakSanitizer would report as leaks at exit. Our own allocations stay checked.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libOSMesa.so\n";
}
