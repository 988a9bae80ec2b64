// Under AddressSanitizer (JOINTD_ASAN): Fast DDS 2.9.1 itself deletes an RTPSReader member
// through a pointer of the wrong size (RTPSReader::~RTPSReader, on participant deletion), which
// ASan reports as new-delete-type-mismatch and aborts on (every jointctl DDS command at exit).
// That one check is off in programs that use Fast DDS; everything else ASan checks stays on.
// Compile this file INTO each such executable (jointd, jointctl, the DDS tests): the runtime
// looks the hook up at start, so a copy inside a static library would not be linked in.
#if defined(__SANITIZE_ADDRESS__)
#define JOINTD_HAS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JOINTD_HAS_ASAN 1
#endif
#endif

#ifdef JOINTD_HAS_ASAN
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif
