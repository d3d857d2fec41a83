/* campaign_journal.h - the campaign's journal, DIR/campaign.journal: a header line naming the
 * campaign (a hash of plan_identity), then one line per finished run, appended with one
 * write() and made durable with fsync() before the run counts as done. Each line carries its
 * own checksum, so a line torn by a power loss is recognised, dropped and run again. Rows hold
 * every number in hexadecimal floating point: read back, they are bit for bit what the run
 * computed, so the sweep.csv of a resumed campaign equals an uninterrupted one's. */
#ifndef CAMPAIGN_JOURNAL_H
#define CAMPAIGN_JOURNAL_H

#include <stdint.h>

#include "campaign_row.h"

typedef struct {
    int fd;
    char path[4096];
    long n_runs;
    campaign_row *rows;   /* n_runs, by run index; done[r] says which are filled */
    unsigned char *done;
    long n_done, n_failed, n_resumed;
    int dropped_torn;     /* 1: a torn last line was cut off when opening */
} campaign_journal;

uint64_t journal_hash(const char *text);

/* A hash of this program's executable (/proc/self/exe), part of the campaign's identity:
 * rows computed by another build (the lead may change the numerics) are not mixed in. 0 when
 * the file cannot be read. */
uint64_t journal_build_id(void);

/* Opens (creating DIR and the journal when new) and locks the journal of the campaign whose
 * identity hash is `id`, reading back its rows. -1 with a message when it cannot, 2 when the
 * journal belongs to another campaign or another process holds it (bad input), 0 on success.
 * restart: discard the rows of any earlier campaign there and start anew. */
int journal_open(campaign_journal *j, const char *dir, uint64_t id, long n_runs, int restart);

/* Appends one row durably; 0, or -1 with a message (disk full: the campaign stops). */
int journal_append(campaign_journal *j, const campaign_row *row);

void journal_close(campaign_journal *j);

#endif
