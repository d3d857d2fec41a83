/* hd_colormap.c - piecewise-linear colour maps through published anchor colours. */
#include "hd_colormap.h"

#include <math.h>

/* viridis at v = 0, 0.1, ..., 1 (matplotlib's table sampled at 11 points) */
static const unsigned viridis[11] = {0x440154, 0x482475, 0x414487, 0x355f8d, 0x2a788e, 0x21918c,
                                     0x22a884, 0x44bf70, 0x7ad151, 0xbddf26, 0xfde725};
/* ColorBrewer RdBu-11, from blue (negative) to red (positive) */
static const unsigned rdbu[11] = {0x053061, 0x2166ac, 0x4393c3, 0x92c5de, 0xd1e5f0, 0xf7f7f7,
                                  0xfddbc7, 0xf4a582, 0xd6604d, 0xb2182b, 0x67001f};

unsigned hd_cmap_rgb(hd_cmap map, double v)
{
    if (isnan(v)) return 0x999999;
    const unsigned *t = map == HD_CMAP_RDBU ? rdbu : viridis;
    if (v < 0) v = 0;
    if (v > 1) v = 1;
    double x = v * 10;
    int k = (int)x;
    if (k >= 10) k = 9;
    double a = x - k;
    unsigned c = 0;
    for (int sh = 16; sh >= 0; sh -= 8) {
        double lo = (t[k] >> sh) & 0xff, hi = (t[k + 1] >> sh) & 0xff;
        c |= (unsigned)lround(lo + a * (hi - lo)) << sh;
    }
    return c;
}
