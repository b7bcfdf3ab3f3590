// What a coverage failure looks like, in a person's words: how many pixels, where, and what
// shape the difference has (pixels on an edge, faces missing, a silhouette shifted or scaled).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "check/frame_path.h"
#include "runner/draw_request.h"

namespace shadecheck::check {

// `mismatched`: the pixels (y * width + x) covered in one image only, ascending, as the pass
// left them for `reference`'s winners. The sentence ends without a full stop.
std::string describe_coverage(const runner::FrameResult& frame, const FramePath& reference,
                              const std::vector<std::size_t>& mismatched);

}  // namespace shadecheck::check
