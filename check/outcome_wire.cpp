#include "check/outcome_wire.h"

#include <cstdint>
#include <cstring>

#include "runner/frame_codec.h"

namespace shadecheck::check {

namespace {

// Both ends are one binary: numbers in host byte order, as in runner/frame_codec.h.
template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
bool get(std::string_view in, std::size_t& at, T& value) {
  if (in.size() - at < sizeof value) return false;
  std::memcpy(&value, in.data() + at, sizeof value);
  at += sizeof value;
  return true;
}

constexpr std::size_t kFixedBytes = 8 + 1 + 8 + 1;  // job, status, wall_ms, has_info

}  // namespace

std::string encode_outcome(std::size_t job, const runner::IsolatedResult& outcome) {
  std::string body;
  put<std::uint64_t>(body, job);
  put<std::uint8_t>(body, static_cast<std::uint8_t>(outcome.status));
  put<double>(body, outcome.wall_ms);
  put<std::uint8_t>(body, outcome.info ? 1 : 0);
  // The info's own diagnostics are already among the result's (run_isolated copies them in).
  if (outcome.info) body += runner::wire::encode_info(*outcome.info, Diagnostics{});
  body += runner::wire::encode_result(outcome.diagnostics, outcome.frame);
  std::string record;
  put<std::uint64_t>(record, body.size());
  return record + body;
}

TakeOutcome take_outcome(std::string_view stream, std::size_t& at, std::size_t& job,
                         runner::IsolatedResult& outcome, std::string& error) {
  std::size_t cursor = at;
  std::uint64_t length = 0;
  if (!get(stream, cursor, length) || stream.size() - cursor < length)
    return TakeOutcome::Incomplete;
  const std::string_view body = stream.substr(cursor, length);
  const auto garbled = [&](const char* why) {
    error = why;
    return TakeOutcome::Garbled;
  };
  std::size_t in = 0;
  std::uint64_t job_number = 0;
  std::uint8_t status = 0, has_info = 0;
  double wall_ms = 0.0;
  if (length < kFixedBytes || !get(body, in, job_number) || !get(body, in, status) ||
      !get(body, in, wall_ms) || !get(body, in, has_info))
    return garbled("a worker's record is shorter than its header");
  if (status > static_cast<std::uint8_t>(runner::RunStatus::Unsupported) || has_info > 1)
    return garbled("a worker's record has an unknown status");
  runner::IsolatedResult decoded;
  decoded.status = static_cast<runner::RunStatus>(status);
  decoded.wall_ms = wall_ms;
  runner::wire::Message message;
  if (has_info == 1) {
    if (runner::wire::take_message(body, in, message, error) != runner::wire::Take::Message ||
        message.kind != runner::wire::MessageKind::Info)
      return garbled("a worker's record has no backend info where it says it has");
    auto info = runner::wire::decode_info(message.payload);
    if (!info) return garbled("a worker's backend info does not decode");
    decoded.info = std::move(info->info);
  }
  if (runner::wire::take_message(body, in, message, error) != runner::wire::Take::Message ||
      message.kind != runner::wire::MessageKind::Result || in != body.size())
    return garbled("a worker's record does not end in one result message");
  auto result = runner::wire::decode_result(message.payload);
  if (!result) return garbled("a worker's result message does not decode");
  decoded.diagnostics = std::move(result->diagnostics);
  decoded.frame = std::move(result->frame);
  job = static_cast<std::size_t>(job_number);
  outcome = std::move(decoded);
  at = cursor + length;
  return TakeOutcome::Outcome;
}

}  // namespace shadecheck::check
