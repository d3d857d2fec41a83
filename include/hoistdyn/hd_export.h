/* hd_export.h - HD_API marks what libhoistdyn exports. The library is built with
 * -fvisibility=hidden, so everything else in it (the rope model, the integrator, the CLI's
 * helpers) stays private and can change without breaking programs linked against it. */
#ifndef HOISTDYN_EXPORT_H
#define HOISTDYN_EXPORT_H

#if defined(__GNUC__) || defined(__clang__)
#define HD_API __attribute__((visibility("default")))
#else
#define HD_API
#endif

#endif
