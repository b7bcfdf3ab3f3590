// How a check worker hands one draw's raw result (runner::IsolatedResult) to the parent
// (check/parallel_run.h). The frame and the backend's info travel in the runner's own wire
// messages (runner/frame_codec.h), so a frame reaches the judge bit-identical to what the
// draw's child read back, whichever worker drew it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "runner/isolated_run.h"

namespace shadecheck::check {

// A record: an 8-byte length, then the job number, the status, the wall time, the info
// message when there is one, and the result message (diagnostics and frame).
std::string encode_outcome(std::size_t job, const runner::IsolatedResult& outcome);

enum class TakeOutcome { Outcome, Incomplete, Garbled };

// Takes the record that starts at `at` in a stream still arriving and moves `at` past it.
// Garbled: the record does not decode (the reason in `error`); nothing after it can be trusted.
TakeOutcome take_outcome(std::string_view stream, std::size_t& at, std::size_t& job,
                         runner::IsolatedResult& outcome, std::string& error);

}  // namespace shadecheck::check
