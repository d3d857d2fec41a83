/* replay: runs a fuzz target's LLVMFuzzerTestOneInput on files, without libFuzzer, so that the
 * seed corpus and every input a fuzzer once crashed on (fuzz/regressions/) are regression
 * tests of the ordinary builds (and, under make test-asan, of the sanitizers).
 * Usage: replay_<target> FILE...; exit 0 when every input ran (a failure aborts). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

int main(int argc, char **argv)
{
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    for (int k = 1; k < argc; k++) {
        FILE *f = fopen(argv[k], "rb");
        if (!f) return 2;
        static uint8_t buf[1 << 20];
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        uint8_t *copy = malloc(n ? n : 1);   /* exactly n bytes, so overreads are seen */
        if (!copy) return 1;
        for (size_t i = 0; i < n; i++) copy[i] = buf[i];
        LLVMFuzzerTestOneInput(copy, n);
        free(copy);
    }
    return 0;
}
