// What the tradeoff added to the runner travels intact: the repeated frame times (the 32-bit
// indices and the child environment are drawn for real in sweep_test.cpp).
#include <gtest/gtest.h>

#include "runner/frame_codec.h"

namespace shadecheck::runner {
namespace {

TEST(FrameCodec, CarriesTheTimedFrames) {
  FrameResult frame;
  frame.width = frame.height = 1;
  frame.rgba = {0.25F, 0.5F, 0.75F, 1.0F};
  frame.first_frame_ms = 9.0;
  frame.frame_ms = 1.5;
  frame.frame_times_ms = {1.25, 1.75, 1.5};
  const std::string stream = wire::encode_result(Diagnostics{}, frame);
  std::string error;
  const auto messages = wire::split_messages(stream, error);
  ASSERT_TRUE(messages.has_value()) << error;
  const auto decoded = wire::decode_result(messages->front().payload);
  ASSERT_TRUE(decoded.has_value());
  ASSERT_TRUE(decoded->frame.has_value());
  EXPECT_EQ(decoded->frame->frame_times_ms, frame.frame_times_ms);
  EXPECT_EQ(decoded->frame->frame_ms, 1.5);
}

TEST(FrameCodec, ATruncatedTimeListDoesNotDecode) {
  FrameResult frame;
  frame.frame_times_ms = {1.0, 2.0};
  const std::string stream = wire::encode_result(Diagnostics{}, frame);
  const std::string_view payload = std::string_view(stream).substr(wire::kHeaderBytes);
  EXPECT_FALSE(wire::decode_result(payload.substr(0, payload.size() - 4)).has_value());
}

TEST(DrawRequest, TimesNothingExtraByDefault) {
  const DrawRequest request;
  EXPECT_EQ(request.timed_frames, 0);
  EXPECT_EQ(request.timing_budget_ms, 0.0);
  EXPECT_FALSE(request.wide_indices);
}

}  // namespace
}  // namespace shadecheck::runner
