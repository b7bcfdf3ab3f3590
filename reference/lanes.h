// The bounds' propagation's lanes (propagation.h) are the fast path's (fastpath/lanes.h), under
// the reference's names, which the propagation's code uses.
#pragma once

#include "fastpath/lanes.h"

namespace shadecheck::reference {

using fastpath::abs;
using fastpath::any;
using fastpath::broadcast;
using fastpath::LaneBits;
using fastpath::Lanes;
using fastpath::load_lanes;
using fastpath::max_lanes;

}  // namespace shadecheck::reference
