// The record a check worker sends its parent: a draw's raw result, bit for bit.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "check/outcome_wire.h"

namespace shadecheck::check {
namespace {

runner::IsolatedResult drawn() {
  runner::IsolatedResult r;
  r.status = runner::RunStatus::Ok;
  r.wall_ms = 123.25;
  runner::BackendInfo info;
  info.kind = runner::BackendKind::Softpipe;
  info.renderer = "softpipe";
  info.version = "3.3 (Compatibility Profile) Mesa 22.3.6";
  info.subpixel_bits = 4;
  info.fragment.mediump_mantissa_bits = 23;
  r.info = info;
  r.diagnostics.warning("", 0, 0, "backend-canary", "a canary's warning");
  runner::FrameResult frame;
  frame.width = 2;
  frame.height = 1;
  frame.rgba = {0.1f, -1.0f, std::nanf(""), 1e-40f, 0.5f, 0.25f, 0.125f, -0.0f};
  frame.varyings.push_back({"v_Color", 4, {1.0f, 2.0f, 3.0f, 4.0f}});
  frame.first_frame_ms = 7.5;
  frame.frame_ms = 0.75;
  r.frame = frame;
  return r;
}

TEST(OutcomeWire, ARecordRoundTripsBitForBit) {
  const auto sent = drawn();
  const std::string stream = encode_outcome(17, sent) + encode_outcome(3, runner::IsolatedResult{});
  std::size_t at = 0, job = 0;
  runner::IsolatedResult got;
  std::string error;
  ASSERT_EQ(take_outcome(stream, at, job, got, error), TakeOutcome::Outcome) << error;
  EXPECT_EQ(job, 17u);
  EXPECT_EQ(got.status, runner::RunStatus::Ok);
  EXPECT_EQ(got.wall_ms, 123.25);
  ASSERT_TRUE(got.info && got.frame);
  EXPECT_EQ(got.info->version, sent.info->version);
  EXPECT_EQ(got.info->kind, runner::BackendKind::Softpipe);
  EXPECT_EQ(got.info->fragment.mediump_mantissa_bits, 23);
  ASSERT_EQ(got.frame->rgba.size(), sent.frame->rgba.size());
  EXPECT_EQ(std::memcmp(got.frame->rgba.data(), sent.frame->rgba.data(),
                        sent.frame->rgba.size() * sizeof(float)),
            0);
  ASSERT_EQ(got.frame->varyings.size(), 1u);
  EXPECT_EQ(got.frame->varyings[0].values, sent.frame->varyings[0].values);
  ASSERT_EQ(got.diagnostics.items().size(), 1u);
  EXPECT_EQ(got.diagnostics.items()[0].rule, "backend-canary");
  // The second record: a crash with no info and no frame.
  ASSERT_EQ(take_outcome(stream, at, job, got, error), TakeOutcome::Outcome) << error;
  EXPECT_EQ(job, 3u);
  EXPECT_EQ(got.status, runner::RunStatus::Crashed);
  EXPECT_FALSE(got.info || got.frame);
  EXPECT_EQ(at, stream.size());
}

TEST(OutcomeWire, AHalfRecordWaitsAndGarbageIsRefused) {
  const std::string record = encode_outcome(1, drawn());
  std::size_t at = 0, job = 0;
  runner::IsolatedResult got;
  std::string error;
  EXPECT_EQ(
      take_outcome(std::string_view(record).substr(0, record.size() / 2), at, job, got, error),
      TakeOutcome::Incomplete);
  EXPECT_EQ(at, 0u);
  std::string bad = record;
  bad[8 + 8] = 42;  // the status byte
  EXPECT_EQ(take_outcome(bad, at, job, got, error), TakeOutcome::Garbled);
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace shadecheck::check
