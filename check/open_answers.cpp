#include "check/open_answers.h"

#include <algorithm>
#include <cstdint>
#include <iterator>

namespace shadecheck::check {

namespace {

// A disputed pixel and the fragments it may be judged against instead of its own.
struct Dispute {
  std::size_t pixel = 0;
  std::int32_t own = -1;
  std::vector<std::int32_t> others;
  std::int32_t rival = -1;  // of `others`, the depth rival, if any
  std::size_t next = 0;     // the one being tried
  bool settled = false;
};

std::vector<std::size_t> disputed(const FrameImages& images) {
  std::vector<std::size_t> out;
  std::set_union(images.beyond->begin(), images.beyond->end(), images.mismatched->begin(),
                 images.mismatched->end(), std::back_inserter(out));
  return out;
}

}  // namespace

Comparison take_open_answers(const runner::FrameResult& frame, FramePath& path,
                             const FrameImages& images, Comparison first) {
  const std::vector<reference::UndecidedPixel> undecided = path.undecided_pixels();
  first.undecided_pixels = undecided.size();
  if (images.beyond == nullptr || images.mismatched == nullptr) return first;

  std::vector<Dispute> disputes;
  for (const std::size_t pixel : disputed(images)) {
    Dispute d;
    d.pixel = pixel;
    d.own = path.winner(pixel);
    const auto u = std::lower_bound(
        undecided.begin(), undecided.end(), pixel,
        [](const reference::UndecidedPixel& p, std::size_t at) { return p.pixel < at; });
    if (u != undecided.end() && u->pixel == pixel)
      d.others.assign(u->candidates.begin() + 1, u->candidates.end());
    if (const std::int32_t rival = path.rival(pixel); rival >= 0 && rival != d.own) {
      d.rival = rival;
      if (std::find(d.others.begin(), d.others.end(), rival) == d.others.end())
        d.others.push_back(rival);
    }
    if (!d.others.empty()) disputes.push_back(std::move(d));
  }
  if (disputes.empty()) return first;

  // Each round tries every unsettled pixel's next answer; pixels are judged on their own, so one
  // pixel's answer does not change another's judgement.
  Comparison c = std::move(first);
  bool judged_as_left = true;  // whether `c` judged the winners as they now are
  for (bool trying = true; trying;) {
    trying = false;
    for (Dispute& d : disputes)
      if (!d.settled) {
        path.set_winner(d.pixel, d.others[d.next]);
        trying = true;
      }
    if (!trying) break;
    c = path.compare(frame, images);
    judged_as_left = true;
    const std::vector<std::size_t> still = disputed(images);
    for (Dispute& d : disputes) {
      if (d.settled) continue;
      if (!std::binary_search(still.begin(), still.end(), d.pixel)) {
        d.settled = true;
      } else if (++d.next == d.others.size()) {
        path.set_winner(d.pixel, d.own);
        d.settled = true;
        d.next = d.others.size();  // none taken
        judged_as_left = false;
      }
    }
  }
  if (!judged_as_left) c = path.compare(frame, images);
  c.undecided_pixels = undecided.size();
  for (const Dispute& d : disputes) {
    if (d.next >= d.others.size()) continue;
    if (d.others[d.next] == d.rival)
      ++c.depth_order_ties;
    else
      ++c.undecided_taken;
  }
  return c;
}

}  // namespace shadecheck::check
