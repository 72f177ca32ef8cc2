#include "bench/image_error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rc::bench {

ImageError measureError(const Image& image, const Image& reference)
{
    constexpr int kColourChannels = 3;
    constexpr double kPeak = 255.0;
    constexpr double kIdenticalPsnr = 999.0;
    ImageError e;
    double squared = 0;
    long off = 0, off_by_more_than_2 = 0;
    constexpr int kHardCaseLevels = 2;
    const long pixels = long(image.width) * image.height;
    for (long p = 0; p < pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < kColourChannels; ++c) {
            const int d = std::abs(int(image.rgba[p * kBytesPerPixel + c]) -
                                   int(reference.rgba[p * kBytesPerPixel + c]));
            worst = std::max(worst, d);
            squared += double(d) * d;
        }
        e.max_abs = std::max(e.max_abs, worst);
        off += worst > 1;
        off_by_more_than_2 += worst > kHardCaseLevels;
    }
    e.share_off_by_more = double(off) / double(pixels);
    e.share_off_by_more_than_2 = double(off_by_more_than_2) / double(pixels);
    const double mse = squared / (double(pixels) * kColourChannels);
    e.psnr_db = mse == 0 ? kIdenticalPsnr : 10 * std::log10(kPeak * kPeak / mse);
    return e;
}

} // namespace rc::bench
