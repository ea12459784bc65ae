/*
 * child_proc.h - run the ase_rac binary under test as a child process: its stderr is
 * collected (start line, messages, summary), exit codes are waited for with a timeout.
 * Also the plant-side receive helpers shared by the end-to-end tests.
 */
#ifndef RAC_TEST_CHILD_PROC_H
#define RAC_TEST_CHILD_PROC_H

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mav_peer.h"

static const char *g_bin; /* path of the binary under test */

typedef struct {
    pid_t pid;
    int err_fd;      /* child's stderr */
    char text[16384];
    size_t len;
} child;

/* Start the binary with argv, its stderr captured; in_child (may be NULL) runs in the child
   just before exec (e.g. to take rights away from it). */
static inline int child_start_with(child *c, char *const argv[], void (*in_child)(void))
{
    int p[2];
    memset(c, 0, sizeof *c);
    if (pipe(p) != 0) {
        return -1;
    }
    c->pid = fork();
    if (c->pid < 0) {
        return -1;
    }
    if (c->pid == 0) {
        if (in_child != NULL) {
            in_child();
        }
        (void)dup2(p[1], 2);
        (void)close(p[0]);
        (void)close(p[1]);
        execv(g_bin, argv);
        _exit(127);
    }
    (void)close(p[1]);
    c->err_fd = p[0];
    (void)fcntl(c->err_fd, F_SETFL, O_NONBLOCK);
    return 0;
}

static inline int child_start(child *c, char *const argv[])
{
    return child_start_with(c, argv, NULL);
}

static inline void child_read(child *c, int timeout_ms)
{
    struct pollfd pf = {c->err_fd, POLLIN, 0};
    if (poll(&pf, 1, timeout_ms) > 0 && c->len + 1u < sizeof c->text) {
        const ssize_t n = read(c->err_fd, c->text + c->len, sizeof c->text - 1u - c->len);
        if (n > 0) {
            c->len += (size_t)n;
            c->text[c->len] = '\0';
        }
    }
}

/* Wait until stderr contains s. */
static inline bool child_expect(child *c, const char *s, int timeout_ms)
{
    const int64_t end = rt_now_ns() + (int64_t)timeout_ms * 1000000LL;
    while (strstr(c->text, s) == NULL) {
        if (rt_now_ns() > end) {
            return false;
        }
        child_read(c, 50);
    }
    return true;
}

/* Exit code, or -1 (child killed) if it did not exit within timeout_ms. */
static inline int child_wait(child *c, int timeout_ms)
{
    const int64_t end = rt_now_ns() + (int64_t)timeout_ms * 1000000LL;
    int status = 0;
    for (;;) {
        child_read(c, 10);
        const pid_t r = waitpid(c->pid, &status, WNOHANG);
        if (r == c->pid) {
            break;
        }
        if (rt_now_ns() > end) {
            (void)kill(c->pid, SIGKILL);
            (void)waitpid(c->pid, &status, 0);
            (void)close(c->err_fd);
            return -1;
        }
    }
    for (int i = 0; i < 5; ++i) {
        child_read(c, 10);
    }
    (void)close(c->err_fd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static inline uint16_t bound_port(const child *c)
{
    const char *p = strstr(c->text, "mav_bind=127.0.0.1:");
    return p ? (uint16_t)atoi(p + strlen("mav_bind=127.0.0.1:")) : 0u;
}

static inline int run_quick(char *const argv[], child *c)
{
    if (child_start(c, argv) != 0) {
        return -2;
    }
    return child_wait(c, 10000);
}

static inline bool recv_cmd(mav_peer *plant, mavlink_ase_hil_command_t *cmd, int timeout_ms)
{
    mavlink_message_t msg;
    if (!peer_recv(plant, MAVLINK_MSG_ID_ASE_HIL_COMMAND, &msg, timeout_ms)) {
        return false;
    }
    mavlink_msg_ase_hil_command_decode(&msg, cmd);
    return true;
}

/* The command echoing k; older commands still queued (answered late) are skipped, so one
   late answer does not shift every later comparison. */
static inline bool recv_cmd_echo(mav_peer *plant, uint32_t k, mavlink_ase_hil_command_t *cmd,
                                 int timeout_ms)
{
    const int64_t end = rt_now_ns() + (int64_t)timeout_ms * 1000000LL;
    for (;;) {
        const int64_t left_ms = (end - rt_now_ns()) / 1000000LL;
        if (left_ms < 0 || !recv_cmd(plant, cmd, (int)left_ms)) {
            return false;
        }
        if (cmd->sample_echo == k) {
            return true;
        }
    }
}

static inline bool recv_status(mav_peer *p, mavlink_ase_ctrl_status_t *st, int timeout_ms)
{
    mavlink_message_t msg;
    if (!peer_recv(p, MAVLINK_MSG_ID_ASE_CTRL_STATUS, &msg, timeout_ms)) {
        return false;
    }
    mavlink_msg_ase_ctrl_status_decode(&msg, st);
    return true;
}

/*
 * The answer to one sample on the plant peer: ASE_CTRL_STATUS then ASE_HIL_COMMAND of the
 * same sample (status first, so a lockstep plant that has the command has the status too).
 * Other messages (heartbeats) are skipped. Returns false on timeout or wrong order.
 */
static inline bool recv_step(mav_peer *plant, mavlink_ase_hil_command_t *cmd,
                      mavlink_ase_ctrl_status_t *st, int timeout_ms)
{
    if (!recv_status(plant, st, timeout_ms)) {
        return false;
    }
    return recv_cmd(plant, cmd, timeout_ms) && cmd->sample_echo == st->sample;
}

#endif
