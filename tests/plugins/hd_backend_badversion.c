/* A plugin built against another interface version: the loader must refuse it. */
#include "hoistdyn/hd_backend.h"

static const hd_backend_api api = {.version = 999, .name = "badversion"};

const hd_backend_api *hd_backend_entry(void);
const hd_backend_api *hd_backend_entry(void) { return &api; }
