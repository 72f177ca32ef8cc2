// Where the kernels stop computing a highlight (kernels/power.cl): max(r.v, 0)^ksp is
// taken as 0 where ksp log2 max(r.v, 0) is below a floor, chosen per scene so that what
// is dropped, ks S I x^ksp in any channel, stays under kHighlightDroppedLog2 (2^-24, a
// sixty-five-thousandth of an 8-bit step). The drop lets the kernel skip the log and the
// exponential wherever a steep highlight cannot reach that floor.
#pragma once

#include "host/scene/scene.h"

namespace rc {

inline constexpr int kHighlightDroppedLog2 = -24;

// kHighlightDroppedLog2 less log2 of the largest ks S I the scene can form (S = ksm C +
// 1 - ksm is at most max(1, C) for any ksm in [0, 1], a drag's included), rounded down;
// kHighlightDroppedLog2 where that product is at most 1 (AS4: 0.5 x 1.39).
int highlightFloorLog2(const Scene& scene);

} // namespace rc
