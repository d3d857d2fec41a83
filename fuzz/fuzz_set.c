/* Fuzz target: --set assignments (hd_scenario_set), the input split at NUL bytes into up to
 * 64 of them, then hd_scenario_validate. Properties: no crash; refusals have clean one-line
 * messages; a refused assignment leaves the scenario unchanged. */
#include <stdint.h>
#include <stdio.h>

#include "fuzz_common.h"
#include "hd_scenario.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1 << 16) return 0;
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = 0;
    hd_scenario sc;
    hd_error err = {0};
    hd_scenario_default(&sc);
    const char *p = text, *end = text + size;
    for (int k = 0; k < 64 && p <= end; k++) {
        hd_scenario before = sc;
        if (hd_scenario_set(&sc, p, &err) != HD_OK) {
            fuzz_check_message(&err);
            if (memcmp(&before, &sc, sizeof sc) != 0) abort();
        }
        p += strlen(p) + 1;
    }
    if (hd_scenario_validate(&sc, &err) != HD_OK) fuzz_check_message(&err);
    free(text);
    return 0;
}
