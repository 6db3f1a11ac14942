// The error handler every module reports bad input and misuse through (STYLE.md point 5: assert, then
// survive). Debug builds stop with a message naming the call and the bad value; release builds report and
// the caller carries on with its documented safe outcome.
#pragma once

namespace tumble {

/// What went wrong and where.
struct ErrorInfo {
    const char* call;    ///< the public call that was misused, e.g. "PolygonShape::Set"
    const char* message; ///< what was wrong, with the offending value
    const char* file;    ///< source file that detected it
    int line;            ///< line in that file
};

/// A function that is told of every error. It may log, count, throw or abort; if it returns, the engine
/// goes on with the safe outcome documented for the call.
using ErrorHandler = void (*)(const ErrorInfo& info);

/// The handler used when none is set: writes one line to stderr; in debug builds (NDEBUG not defined) it
/// then aborts, so that a bug is caught where it happens.
void DefaultErrorHandler(const ErrorInfo& info);

/// Replaces the error handler (nullptr restores the default) and returns the previous one.
/// The handler is process-wide configuration, set once at start-up or by a test fixture; it is read
/// atomically, so worlds on several threads may report concurrently.
ErrorHandler SetErrorHandler(ErrorHandler handler);

/// The handler in use.
ErrorHandler GetErrorHandler();

/// Formats the message printf-style and passes it to the handler.
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
void ReportError(const char* call, const char* file, int line, const char* format, ...);

} // namespace tumble

/// Reports an error for the public call `call` and then evaluates the rest of the statement the caller
/// writes after it, e.g. `if (count < 3) { TUMBLE_ERROR("PolygonShape::Set", "count %d < 3", count); return false; }`
#define TUMBLE_ERROR(call, ...) ::tumble::ReportError(call, __FILE__, __LINE__, __VA_ARGS__)

/// An internal invariant: checked in debug builds only; a failure is a bug in Tumble, not in the caller.
#ifdef NDEBUG
#define TUMBLE_ASSERT(condition) ((void)0)
#else
#define TUMBLE_ASSERT(condition)                                                                                       \
    ((condition) ? (void)0 : ::tumble::ReportError("internal", __FILE__, __LINE__, "assertion failed: %s", #condition))
#endif
