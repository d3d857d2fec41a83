/* Backends compiled into the program. */
#ifndef HD_BACKEND_BUILTIN_H
#define HD_BACKEND_BUILTIN_H

#include "hd_backend.h"

const hd_backend_api *hd_backend_native_cosim(void);

#endif
