/* Fuzz target: a scenario file's text (hd_scenario_load_string, as hoistdyn run FILE reads
 * it). Properties: no crash or sanitizer report; a refusal has a clean one-line message; a
 * scenario that loads is written by hd_scenario_to_json and read back bit for bit. */
#include <stdint.h>
#include <stdio.h>

#include "fuzz_common.h"
#include "hd_scenario.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void same_or_abort(const hd_scenario *a, const hd_scenario *b)
{
    size_t n;
    const hd_scenario_key *k = hd_scenario_keys(&n);
    for (size_t i = 0; i < n; i++) {
        double x = hd_scenario_key_get(a, &k[i]), y = hd_scenario_key_get(b, &k[i]);
        if (memcmp(&x, &y, sizeof x) != 0) abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > HD_SCENARIO_MAX_BYTES) return 0;   /* the file reader refuses these first */
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = 0;
    hd_scenario sc, back;
    hd_error err = {0};
    hd_scenario_default(&sc);
    if (hd_scenario_load_string(&sc, text, "fuzz", &err) == HD_OK) {
        char *json = hd_scenario_to_json(&sc);
        hd_scenario_default(&back);
        if (!json || hd_scenario_load_string(&back, json, "round trip", &err) != HD_OK) abort();
        same_or_abort(&sc, &back);
        free(json);
        if (hd_scenario_validate(&sc, &err) != HD_OK) fuzz_check_message(&err);
    } else {
        fuzz_check_message(&err);
    }
    free(text);
    return 0;
}
