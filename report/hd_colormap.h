/* hd_colormap.h - colour maps for the report's colour-map figures.
 *
 * viridis (matplotlib's default, van der Walt and Smith 2015): perceptually uniform and
 * monotonic in lightness, so equal steps of the value look like equal steps of colour and the
 * map reads correctly in grey scale and for the common colour-vision deficiencies; used for
 * power (scalograms). A rainbow map is neither: its bright yellow and cyan bands invent edges.
 * RdBu (ColorBrewer's diverging red-blue): for signed quantities (rope displacement), white at
 * zero, lightness falling symmetrically towards both signs. */
#ifndef HD_COLORMAP_H
#define HD_COLORMAP_H

typedef enum { HD_CMAP_VIRIDIS, HD_CMAP_RDBU } hd_cmap;

/* Colour at v in [0, 1] (clamped; NaN gives grey) as 0xRRGGBB. For HD_CMAP_RDBU 0 is blue, 0.5
 * white, 1 red. */
unsigned hd_cmap_rgb(hd_cmap map, double v);

#endif
