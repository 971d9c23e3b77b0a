// ThreadSanitizer suppressions for Debian's Cyclone DDS, compiled into every
// DDS test executable (pecman_add_dds_test) and the echo peer.
//
// libddsc is not TSan-instrumented: its internal threads (recv, tev, gc,
// dq.builtins) synchronise through ddsrt atomics TSan cannot see, so TSan
// reports races between them inside libddsc (memcpy/recvmsg/sendmsg/free
// interceptors). Only reports with a libddsc frame in a stack are suppressed;
// races in our own code still fail the test.
#if defined(__SANITIZE_THREAD__)
extern "C" const char* __tsan_default_suppressions();
extern "C" const char* __tsan_default_suppressions() { return "race:libddsc.so.0debian\n"; }
#endif
