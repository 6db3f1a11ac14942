#include "tumble/error.h"

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace tumble {

namespace {
// Process-wide configuration, not simulation state: see SetErrorHandler.
std::atomic<ErrorHandler> currentHandler{&DefaultErrorHandler};
} // namespace

void DefaultErrorHandler(const ErrorInfo& info) {
    std::fprintf(stderr, "tumble: error in %s: %s (%s:%d)\n", info.call, info.message, info.file, info.line);
#ifndef NDEBUG
    std::abort();
#endif
}

ErrorHandler SetErrorHandler(ErrorHandler handler) {
    return currentHandler.exchange(handler != nullptr ? handler : &DefaultErrorHandler);
}

ErrorHandler GetErrorHandler() {
    return currentHandler.load();
}

void ReportError(const char* call, const char* file, int line, const char* format, ...) {
    char message[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(message, sizeof message, format, args);
    va_end(args);
    currentHandler.load()(ErrorInfo{call, message, file, line});
}

} // namespace tumble
