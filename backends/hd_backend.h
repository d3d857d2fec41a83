/* hd_backend.h - the plugin interface lives in the public headers (include/hoistdyn/), so
 * that a plugin built in this tree and one built outside it against the installed headers
 * see the same definitions; this file keeps the short include name for the code in here. */
#ifndef HD_BACKEND_SHIM_H
#define HD_BACKEND_SHIM_H

#include "../include/hoistdyn/hd_backend.h" /* relative: works with only backends/ on the include path */

#endif
