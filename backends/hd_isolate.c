/* --isolate: the engine in a child process, so that a plugin that crashes or aborts fails
 * the run (exit 1, the signal named) instead of taking hoistdyn down.
 *
 * Each engine the proxy creates is a forked child that holds the real engine; the two share
 * one page of memory (loads, body states, the engine's saved state) and a socket pair that
 * carries one byte per command and one per reply (a dead child reads as end of file, and
 * MSG_NOSIGNAL keeps a write to it from raising SIGPIPE here). To cost one round trip per
 * engine step and no more, the child copies the engine's body states and its save_state()
 * bytes into the page after every command; get_state, save_state and state_size read them
 * there; restore_state, set_state and set_mass are queued in the page and applied by the
 * child before the next step (or at once, when a read needs them). The measured cost is in
 * docs/backends.md. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hd_registry.h"

enum { MAX_BODIES = 8, STATE_MAX = 16384 };

typedef struct {
    int n;
    double h, loads[3 * MAX_BODIES];
    int rc;
    char err[512], phase[32];
    hd_body_state bodies[MAX_BODIES], set_bodies[MAX_BODIES];
    int pending_set, pending_restore, pending_mass[MAX_BODIES];
    double mass[MAX_BODIES], inertia[MAX_BODIES];
    size_t state_size;
    unsigned char state[STATE_MAX], restore[STATE_MAX];
} page;

typedef struct {
    pid_t pid;
    int fd;
    int dead;
    char why[256];
    page *pg;
} proxy;

static hd_backend_api inner, table;

/* ---- the child ---- */

static void publish(void *e, page *pg)
{
    inner.get_state(e, pg->bodies);
    inner.save_state(e, pg->state);
}

static void apply_pending(void *e, page *pg)
{
    if (pg->pending_restore) inner.restore_state(e, pg->restore), pg->pending_restore = 0;
    if (pg->pending_set) inner.set_state(e, pg->set_bodies), pg->pending_set = 0;
    for (int i = 0; i < pg->n; i++)
        if (pg->pending_mass[i]) {
            pg->pending_mass[i] = 0;
            if (inner.set_mass(e, i, pg->mass[i], pg->inertia[i]) != 0 && pg->rc == 0) {
                pg->rc = -1;
                snprintf(pg->err, sizeof pg->err, "set_mass(%d, %g, %g) refused", i, pg->mass[i], pg->inertia[i]);
            }
        }
}

static void serve(int fd, page *pg, const hd_body_desc *bodies, int n, const hd_backend_setting *set, int n_set)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL); /* dies with the program */
    snprintf(pg->phase, sizeof pg->phase, "create()");
    void *e = hd_backend_create(&inner, set, n_set, bodies, n, pg->err, sizeof pg->err);
    if (e) {
        pg->state_size = inner.state_size(e);
        if (pg->state_size > STATE_MAX) {
            snprintf(pg->err, sizeof pg->err, "its state of %zu bytes exceeds the %d that --isolate carries",
                     pg->state_size, STATE_MAX);
            inner.destroy(e);
            e = NULL;
        } else {
            publish(e, pg);
        }
    }
    char c = e ? 'k' : 'f';
    if (send(fd, &c, 1, MSG_NOSIGNAL) != 1 || !e) _exit(0);
    for (;;) {
        ssize_t got = recv(fd, &c, 1, 0);
        if (got < 0 && errno == EINTR) continue;
        if (got != 1 || c == 'q') break;
        pg->rc = 0, pg->err[0] = 0;
        snprintf(pg->phase, sizeof pg->phase, c == 's' ? "step()" : "restore_state()");
        apply_pending(e, pg);
        if (c == 's' && pg->rc == 0) pg->rc = inner.step(e, pg->h, pg->loads, pg->err, sizeof pg->err);
        publish(e, pg);
        if (send(fd, "r", 1, MSG_NOSIGNAL) != 1) break;
    }
    snprintf(pg->phase, sizeof pg->phase, "destroy()");
    inner.destroy(e);
    _exit(0);
}

/* ---- the program's side ---- */

static void died(proxy *p)
{
    if (p->dead) return;
    p->dead = 1;
    int status = 0;
    if (waitpid(p->pid, &status, 0) == p->pid && WIFSIGNALED(status))
        snprintf(p->why, sizeof p->why, "the %s engine process died of signal %d (%s) in %s", inner.name,
                 WTERMSIG(status), strsignal(WTERMSIG(status)), p->pg->phase);
    else
        snprintf(p->why, sizeof p->why, "the %s engine process exited (status %d) in %s", inner.name,
                 WIFEXITED(status) ? WEXITSTATUS(status) : -1, p->pg->phase);
}

/* one command and its reply; -1 when the child is gone */
static int call(proxy *p, char cmd)
{
    char c;
    if (p->dead) return -1;
    if (send(p->fd, &cmd, 1, MSG_NOSIGNAL) != 1) {
        died(p);
        return -1;
    }
    for (;;) {
        ssize_t got = recv(p->fd, &c, 1, 0);
        if (got == 1) return 0;
        if (got < 0 && errno == EINTR) continue;
        died(p);
        return -1;
    }
}

static void free_proxy(proxy *p)
{
    if (p->fd >= 0) close(p->fd);
    if (p->pg) munmap(p->pg, sizeof *p->pg);
    free(p);
}

static void *p_create_with(const hd_body_desc *bodies, int n, const hd_backend_setting *set, int n_set, char *err,
                           int errlen)
{
    if (n < 1 || n > MAX_BODIES) {
        snprintf(err, (size_t)errlen, "--isolate takes 1 to %d bodies, got %d", MAX_BODIES, n);
        return NULL;
    }
    proxy *p = calloc(1, sizeof *p);
    int sv[2];
    if (!p) return NULL;
    p->fd = -1;
    p->pg = mmap(NULL, sizeof *p->pg, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (p->pg == MAP_FAILED || socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) {
        if (p->pg == MAP_FAILED) p->pg = NULL;
        snprintf(err, (size_t)errlen, "--isolate: no shared memory or socket pair (%s)", strerror(errno));
        free_proxy(p);
        return NULL;
    }
    p->pg->n = n;
    fflush(NULL);
    p->pid = fork();
    if (p->pid == 0) {
        close(sv[0]);
        serve(sv[1], p->pg, bodies, n, set, n_set);
    }
    close(sv[1]);
    p->fd = sv[0];
    char c = 0;
    ssize_t got;
    while ((got = recv(p->fd, &c, 1, 0)) < 0 && errno == EINTR) {
    }
    if (p->pid < 0 || got != 1 || c != 'k') {
        if (p->pid < 0) snprintf(err, (size_t)errlen, "--isolate: fork failed (%s)", strerror(errno));
        else if (got != 1) died(p), snprintf(err, (size_t)errlen, "%s", p->why);
        else snprintf(err, (size_t)errlen, "%s", p->pg->err);
        if (p->pid > 0 && !p->dead) waitpid(p->pid, NULL, 0);
        free_proxy(p);
        return NULL;
    }
    return p;
}

static void *p_create(const hd_body_desc *bodies, int n, char *err, int errlen)
{
    return p_create_with(bodies, n, NULL, 0, err, errlen);
}

static void p_destroy(void *e)
{
    proxy *p = e;
    if (!p) return;
    if (!p->dead && send(p->fd, "q", 1, MSG_NOSIGNAL) == 1) waitpid(p->pid, NULL, 0);
    else if (!p->dead) died(p);
    free_proxy(p);
}

static int p_step(void *e, double h, const double *loads, char *err, int errlen)
{
    proxy *p = e;
    p->pg->h = h;
    memcpy(p->pg->loads, loads, (size_t)(3 * p->pg->n) * sizeof *loads);
    if (call(p, 's') != 0) {
        snprintf(err, (size_t)errlen, "%s", p->why);
        return -1;
    }
    if (p->pg->rc != 0) snprintf(err, (size_t)errlen, "%s", p->pg->err);
    return p->pg->rc;
}

static int pending(const proxy *p)
{
    int any = p->pg->pending_restore || p->pg->pending_set;
    for (int i = 0; i < p->pg->n; i++) any |= p->pg->pending_mass[i];
    return any;
}

/* reads must see the queued changes */
static void sync_child(proxy *p)
{
    if (pending(p) && call(p, 'y') != 0)
        for (int i = 0; i < p->pg->n; i++) p->pg->bodies[i] = (hd_body_state){NAN, NAN, NAN, NAN, NAN, NAN};
}

static void p_get_state(const void *e, hd_body_state *out)
{
    proxy *p = (proxy *)e;
    sync_child(p);
    memcpy(out, p->pg->bodies, (size_t)p->pg->n * sizeof *out);
}

static size_t p_state_size(const void *e) { return ((const proxy *)e)->pg->state_size; }

static void p_save_state(const void *e, void *buf)
{
    proxy *p = (proxy *)e;
    sync_child(p);
    memcpy(buf, p->pg->state, p->pg->state_size);
}

static void p_restore_state(void *e, const void *buf)
{
    proxy *p = e;
    memcpy(p->pg->restore, buf, p->pg->state_size);
    memcpy(p->pg->state, buf, p->pg->state_size);
    p->pg->pending_restore = 1, p->pg->pending_set = 0;
}

static void p_set_state(void *e, const hd_body_state *in)
{
    proxy *p = e;
    memcpy(p->pg->set_bodies, in, (size_t)p->pg->n * sizeof *in);
    p->pg->pending_set = 1;
}

static int p_set_mass(void *e, int i, double mass, double inertia)
{
    proxy *p = e;
    if (i < 0 || i >= p->pg->n || !(mass > 0)) return -1;
    p->pg->mass[i] = mass, p->pg->inertia[i] = inertia, p->pg->pending_mass[i] = 1;
    return 0;
}

hd_status hd_backend_isolate(hd_backend_ref *ref, hd_error *err)
{
    if (!ref->api) return hd_error_set(err, HD_EINPUT, "--isolate needs an engine backend; %s has none", ref->name);
    inner = *ref->api;
    table = inner;
    table.create = p_create, table.destroy = p_destroy, table.step = p_step, table.get_state = p_get_state;
    table.state_size = p_state_size, table.save_state = p_save_state, table.restore_state = p_restore_state;
    table.set_state = p_set_state, table.set_mass = inner.set_mass ? p_set_mass : NULL;
    table.create_with = p_create_with;
    table.version = HD_BACKEND_VERSION, table.struct_size = sizeof table;
    ref->api = &table;
    return HD_OK;
}
