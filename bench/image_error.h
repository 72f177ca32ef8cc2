// How far a rendered frame is from the double-precision reference.
#pragma once

#include "host/image/image.h"

namespace rc::bench {

struct ImageError {
    int max_abs = 0;              // largest channel difference, in 1/255 steps
    double share_off_by_more = 0; // share of pixels with some channel off by more than 1/255
    double share_off_by_more_than_2 = 0; // ... by more than 2/255, the hard cases' measure
    double psnr_db = 0;           // over R, G, B; +inf for identical images (reported as 999)
};

ImageError measureError(const Image& image, const Image& reference);

} // namespace rc::bench
