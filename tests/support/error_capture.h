// A test fixture helper: while alive, errors reported through tumble's handler are recorded instead of
// aborting, so tests can assert that bad input is reported and survived.
#pragma once

#include <string>
#include <vector>

#include "tumble/error.h"

namespace tumble::testing {

class ErrorCapture {
  public:
    ErrorCapture() : previous_(SetErrorHandler(&Record)) { Log().clear(); }
    ~ErrorCapture() { SetErrorHandler(previous_); }
    ErrorCapture(const ErrorCapture&) = delete;
    ErrorCapture& operator=(const ErrorCapture&) = delete;

    /// Number of errors reported since this capture started.
    std::size_t Count() const { return Log().size(); }
    /// "call: message" of every error, in order.
    const std::vector<std::string>& Messages() const { return Log(); }
    /// True when an error whose call or message contains `text` was reported.
    bool Saw(const std::string& text) const {
        for (const std::string& m : Log())
            if (m.find(text) != std::string::npos) return true;
        return false;
    }

  private:
    static std::vector<std::string>& Log() {
        static std::vector<std::string> log;
        return log;
    }
    static void Record(const ErrorInfo& info) { Log().push_back(std::string(info.call) + ": " + info.message); }
    ErrorHandler previous_;
};

} // namespace tumble::testing
