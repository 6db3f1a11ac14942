#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/error.h"

namespace {

TEST(ErrorHandler, ReportsCallAndFormattedMessageToTheInstalledHandler) {
    tumble::testing::ErrorCapture capture;
    TUMBLE_ERROR("Example::Call", "value %d is out of range [%d, %d]", 12, 0, 8);
    ASSERT_EQ(capture.Count(), 1u);
    EXPECT_EQ(capture.Messages()[0], "Example::Call: value 12 is out of range [0, 8]");
}

TEST(ErrorHandler, SetReturnsPreviousAndNullRestoresTheDefault) {
    const tumble::ErrorHandler original = tumble::GetErrorHandler();
    EXPECT_EQ(original, &tumble::DefaultErrorHandler);
    {
        tumble::testing::ErrorCapture capture;
        EXPECT_NE(tumble::GetErrorHandler(), &tumble::DefaultErrorHandler);
    }
    EXPECT_EQ(tumble::GetErrorHandler(), original);
    tumble::SetErrorHandler(nullptr);
    EXPECT_EQ(tumble::GetErrorHandler(), &tumble::DefaultErrorHandler);
}

} // namespace
