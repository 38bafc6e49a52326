#include "drape/assert.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace drape {
namespace {

void defaultAssertHandler(const char* expression, const char* message, const char* file, int line) {
  std::fprintf(stderr, "drape: assertion failed: %s (%s) at %s:%d\n", message, expression, file, line);
}

std::atomic<AssertHandler> g_handler{&defaultAssertHandler};

}  // namespace

AssertHandler setAssertHandler(AssertHandler handler) {
  return g_handler.exchange(handler != nullptr ? handler : &defaultAssertHandler);
}

void assertFailed(const char* expression, const char* message, const char* file, int line) {
  g_handler.load()(expression, message, file, line);
  // A handler that returns (instead of throwing or exiting) still must not let execution go on.
  std::abort();
}

}  // namespace drape
