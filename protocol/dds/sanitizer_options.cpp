// Sanitizer defaults for programs that use Fast DDS 2.9.1 (JOINTD_ASAN / JOINTD_TSAN builds).
// Compile this file INTO each such executable (jointd, jointctl, the DDS tests): the runtimes
// look these hooks up at start, so a copy inside a static library would not be linked in.
//  * ASan: Fast DDS deletes readers through a pointer of the wrong size (RTPSReader::~RTPSReader,
//    StatisticsReaderImpl), reported as new-delete-type-mismatch, which aborts every jointctl DDS
//    command at exit. That one check is off; everything else ASan checks stays on.
//  * TSan: the Debian library is not instrumented, so TSan sees only part of its mutex
//    operations and reports "unlock of an unlocked mutex" and lock-order inversions inside it.
//    Reports whose stack runs through the library are suppressed; races in our own (instrumented)
//    code are still reported.
#if defined(__SANITIZE_ADDRESS__)
#define JOINTD_HAS_ASAN 1
#endif
#if defined(__SANITIZE_THREAD__)
#define JOINTD_HAS_TSAN 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JOINTD_HAS_ASAN 1
#endif
#if __has_feature(thread_sanitizer)
#define JOINTD_HAS_TSAN 1
#endif
#endif

#ifdef JOINTD_HAS_ASAN
extern "C" const char* __asan_default_options() {
  return "new_delete_type_mismatch=0";
}
#endif
#ifdef JOINTD_HAS_TSAN
extern "C" const char* __tsan_default_suppressions() {
  return "mutex:libfastrtps.so.2.9\n"
         "deadlock:libfastrtps.so.2.9\n"
         "race:libfastrtps.so.2.9\n";
}
#endif
