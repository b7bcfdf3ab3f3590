// The answers GL leaves the backend. Where two faces are closer in depth than fp32 can order
// (a depth rival), or a pixel's coverage is undecided by the window positions' errors
// (reference/coverage_band.h), GL allows more than one image. A pixel the first judgement finds
// beyond its bound, or covered in one image only, is judged again with each other fragment that
// may win it; it keeps the first that the backend's value fits, or else its own, so that another
// answer never becomes the run's worst error.
#pragma once

#include <cstddef>
#include <vector>

#include "check/compare.h"
#include "check/frame_path.h"

namespace shadecheck::check {

// `first` is the path's judgement of `frame` with `images` (whose beyond and mismatched lists it
// filled), every row covered. Returns the judgement with the other answers taken, and its counts
// of undecided pixels and of those taken.
Comparison take_open_answers(const runner::FrameResult& frame, FramePath& path,
                             const FrameImages& images, Comparison first);

}  // namespace shadecheck::check
