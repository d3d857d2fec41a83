/* Root-and-workers scheduling over MPI point-to-point messages. A worker sends a request
 * carrying the row of the run it just finished (run -1 on its first request); the root
 * answers with the next pending run, or -1 when there is none, after which the worker is
 * done. Rows travel as bytes: every rank runs the same build on the same architecture. */
#include "campaign_mpi.h"

#include <stdlib.h>
#include <string.h>

#ifdef HD_WITH_MPI
#include <mpi.h>
#include <time.h>

enum { TAG_REQUEST = 1, TAG_RUN = 2 };

int campaign_mpi_wanted(void)
{
    /* set by Open MPI's mpirun, by PMIx launchers (also Slurm's srun) and by MPICH's Hydra */
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_RANK");
}

int campaign_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    if (MPI_Init(argc, argv) != MPI_SUCCESS) return -1;
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return 0;
}

void campaign_mpi_finalize(void)
{
    MPI_Finalize();
}

int campaign_mpi_share(int status, long **pending, long *n)
{
    int rank;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    long head[2] = {status, *n};
    MPI_Bcast(head, 2, MPI_LONG, 0, MPI_COMM_WORLD);
    if (head[0] != 0) return (int)head[0];
    if (rank != 0) {
        *n = head[1];
        *pending = malloc((size_t)(*n > 0 ? *n : 1) * sizeof **pending);
        if (!*pending) MPI_Abort(MPI_COMM_WORLD, 1);
    }
    if (*n > 0) MPI_Bcast(*pending, (int)*n, MPI_LONG, 0, MPI_COMM_WORLD);
    return 0;
}

/* The root's state while it hands out runs. */
static struct {
    const long *pending;
    long n, next;
    int active;        /* worker ranks not yet told to stop */
    int failed;        /* a row could not be kept: hand out nothing more */
    pool_row_fn take;
    void *ctx;
} root;

static long next_run(void)
{
    return !root.failed && root.next < root.n ? root.pending[root.next++] : -1;
}

static void answer(const campaign_row *row, int source)
{
    if (row->run >= 0 && !root.failed && root.take(root.ctx, row)) root.failed = 1;
    long k = next_run();
    MPI_Send(&k, 1, MPI_LONG, source, TAG_RUN, MPI_COMM_WORLD);
    if (k < 0) root.active--;
}

void campaign_mpi_poll(void *ctx)
{
    (void)ctx;
    int flag = 1;
    while (root.active > 0 && flag) {
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_REQUEST, MPI_COMM_WORLD, &flag, &st);
        if (!flag) break;
        campaign_row row;
        MPI_Recv(&row, (int)sizeof row, MPI_BYTE, st.MPI_SOURCE, TAG_REQUEST, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        answer(&row, st.MPI_SOURCE);
    }
}

static int run_root(const long *pending, long n, pool_run_fn run, pool_row_fn take, void *ctx, int size)
{
    root.pending = pending, root.n = n, root.next = 0, root.active = size - 1, root.failed = 0;
    root.take = take, root.ctx = ctx;
    campaign_row row;
    for (long k; (k = next_run()) >= 0;) {
        run(ctx, k, &row);   /* answers the others from inside the trip (campaign_mpi_poll) */
        if (take(ctx, &row)) root.failed = 1;
        campaign_mpi_poll(NULL);
    }
    /* the last runs are the workers': wait for them without spinning on a shared core */
    const struct timespec nap = {0, 2000000};
    while (root.active > 0) {
        campaign_mpi_poll(NULL);
        if (root.active > 0) nanosleep(&nap, NULL);
    }
    return root.failed ? -1 : 0;
}

static void run_worker(pool_run_fn run, void *ctx)
{
    campaign_row row;
    memset(&row, 0, sizeof row);
    row.run = -1;
    for (;;) {
        long k;
        MPI_Send(&row, (int)sizeof row, MPI_BYTE, 0, TAG_REQUEST, MPI_COMM_WORLD);
        MPI_Recv(&k, 1, MPI_LONG, 0, TAG_RUN, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (k < 0) return;
        run(ctx, k, &row);
    }
}

int campaign_mpi_run(const long *pending, long n, pool_run_fn run, pool_row_fn take, void *ctx)
{
    int rank, size;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (rank == 0) return run_root(pending, n, run, take, ctx, size);
    run_worker(run, ctx);
    return 0;
}

#else /* without MPI: a campaign runs on local workers only */

int campaign_mpi_wanted(void)
{
    return 0;
}

int campaign_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    (void)argc, (void)argv;
    *rank = 0, *size = 1;
    return -1;
}

void campaign_mpi_finalize(void) {}

int campaign_mpi_share(int status, long **pending, long *n)
{
    (void)pending, (void)n;
    return status;
}

int campaign_mpi_run(const long *pending, long n, pool_run_fn run, pool_row_fn take, void *ctx)
{
    return pool_run(pending, n, 1, run, take, ctx);
}

void campaign_mpi_poll(void *ctx)
{
    (void)ctx;
}

#endif
