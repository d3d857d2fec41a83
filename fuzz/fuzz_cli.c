/* Fuzz target: the command line of hoistdyn run and analyze (cmd_run_parse,
 * cmd_analyze_parse): the input split at NUL bytes into up to 64 arguments, the first byte
 * choosing the command. Everything up to the simulation is exercised (options, --set, a
 * scenario file named on the line, the --out check); nothing is written. Arguments naming
 * /dev, /proc or /sys are skipped: a read of a blocking device would hang the fuzzer, and
 * the size limit on such reads is tested in tests/test_robust.sh. */
#include <getopt.h>
#include <stdint.h>
#include <stdio.h>

#include "commands.h"
#include "fuzz_common.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    /* nothing is read from a terminal; the messages are hidden by -close_fd_mask=3
     * (scripts/fuzz.sh), which keeps libFuzzer's own report */
    if (!freopen("/dev/null", "r", stdin)) abort();
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1 << 16) return 0;
    char *text = malloc(size);
    if (!text) return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = 0;
    char *argv[66];
    int argc = 0;
    argv[argc++] = data[0] & 1 ? "hoistdyn analyze" : "hoistdyn run";
    for (char *p = text; p < text + size && argc < 65; p += strlen(p) + 1) {
        if (strstr(p, "/dev") || strstr(p, "/proc") || strstr(p, "/sys")) {
            free(text);
            return 0;
        }
        argv[argc++] = p;
    }
    argv[argc] = NULL;
    optind = 0;   /* glibc: a full reinitialisation of getopt */
    if (data[0] & 1) {
        cmd_analyze_parse(argc, argv);
    } else {
        run_options *o = malloc(sizeof *o);
        if (o) cmd_run_parse(argc, argv, o);
        free(o);
    }
    free(text);
    return 0;
}
