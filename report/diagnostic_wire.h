// Diagnostics as bytes, for a worker process to send its results to the command that forked
// it (isolation/worker_pool.h). Both ends are the same executable, so the encoding is plain:
// no versioning, native byte order.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "report/diagnostic.h"

namespace shadecheck {

// Appends the encoding of `diags` to `out`.
void encode_diagnostics(const Diagnostics& diags, std::string& out);

// Reads diagnostics encoded at `in`'s front and removes them from it; nullopt when the bytes
// are truncated or garbled.
std::optional<Diagnostics> decode_diagnostics(std::string_view& in);

// A worker's usual result: one string (a module, a document, a count), then the diagnostics.
struct WorkerResult {
  std::string text;
  Diagnostics diagnostics;
};
std::string encode_result(std::string_view text, const Diagnostics& diags);
std::optional<WorkerResult> decode_result(std::string_view bytes);

// The same for one length-prefixed string, for the other fields of a worker's result.
void encode_string(std::string_view text, std::string& out);
std::optional<std::string> decode_string(std::string_view& in);

}  // namespace shadecheck
