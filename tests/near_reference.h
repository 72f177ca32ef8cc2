// A float renderer's frame against the double reference where only a share of the pixels
// may differ (the Embree baselines: float intersections move a grazing ray's hit, and an
// epsilon moves a secondary ray's start).
#pragma once

#include "host/reference/reference.h"
#include "image_compare.h"

#include <gtest/gtest.h>

namespace rc::test {

// Every pixel of `image` within `tolerance`/255 of the reference's but for at most
// `max_share` of them.
inline void expectNearReference(const Image& image, const Scene& scene, int width, int height,
                                int tolerance, double max_share)
{
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, height);
    const Image reference = renderReference(scene, width, height);
    const ImageComparison c = compareImages(image, reference, tolerance);
    const double share = double(c.beyond.size()) / (double(width) * height);
    EXPECT_LE(share, max_share) << c.beyond.size() << " pixels beyond " << tolerance
                                << "/255, the first " << describe(c.beyond.front())
                                << "; largest difference " << c.max_delta;
}

} // namespace rc::test
