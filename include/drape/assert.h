#pragma once
/// \file assert.h
/// Assertions for programmer errors (a bad definition passed to the library, a stale handle used where
/// a live one is required). They are active in every build type: the checks are outside the hot loops.
/// Input from files is validated by the scene loader before it reaches the library, with messages
/// for the user; these asserts are for code that calls the library wrongly.

namespace drape {

/// Called when an assertion fails. The default prints the message and aborts. A test or an
/// application can install its own (for example one that throws) with setAssertHandler.
using AssertHandler = void (*)(const char* expression, const char* message, const char* file, int line);

/// Installs a handler and returns the previous one. Passing nullptr restores the default.
AssertHandler setAssertHandler(AssertHandler handler);

/// Reports a failed assertion through the installed handler.
[[noreturn]] void assertFailed(const char* expression, const char* message, const char* file, int line);

}  // namespace drape

/// Checks a condition that only a programming error can break.
#define DRAPE_ASSERT(condition, message)                                              \
  do {                                                                                \
    if (!(condition)) ::drape::assertFailed(#condition, message, __FILE__, __LINE__); \
  } while (false)
