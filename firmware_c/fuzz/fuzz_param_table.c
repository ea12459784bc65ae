/*
 * fuzz_param_table.c - the parameter table (src/link/param_table.c) as the MAVLink
 * parameter protocol and the command line drive it: lookups by any 16-byte param_id or any
 * name, writes of any value (the wire's float, or a double from --param) to any index,
 * then the core's cross-field check (rac_params_check) on the result, as app.c does.
 *
 * Input: records until the input ends, op byte then its operands:
 *   0 lookup: 16 raw bytes as a param_id (prm_index_id); a hit names that entry but for
 *     ASCII case (its name, then NUL unless 16 long);
 *   1 table name: index byte, 16 bytes of junk after the name's NUL: must find that entry;
 *   2 set by index (wire): index byte, float bits; 3 set by index: index byte, double bits;
 *   4 set by name (command line): length byte (0..31), the name bytes, double bits;
 *   5 when-rule: when, mode, neutral bytes (prm_decide over the declared enums).
 * Invariants: a refused write (any status but PRM_OK) leaves the parameters byte for byte
 * unchanged; an accepted one passed prm_check, reads back as written (rac_real rounding),
 * and differs from before in at most the entries it names; prm_differences(x, x) is 0;
 * prm_decide refuses read-only entries and never applies a disengaged-only entry while the
 * loop is engaged or the commands are off neutral.
 */
#include "fuzz_util.h"

#include <math.h>
#include <strings.h> /* strncasecmp: the harness's own case-insensitive compare (C locale) */

#include "param_table.h"
#include "rac/rac_controller.h"

static void check_write(const rac_params *before, const rac_params *after, prm_status st,
                        int index, double v)
{
    if (st != PRM_OK) {
        FZ_CHECK(memcmp(before, after, sizeof *before) == 0);
        return;
    }
    FZ_CHECK(isfinite(v));
    if (index >= 0) {
        double got = (double)NAN;
        FZ_CHECK(prm_check((unsigned)index, v) == PRM_OK);
        FZ_CHECK(prm_get_at(after, (unsigned)index, &got) == PRM_OK);
        FZ_CHECK(got == (double)(rac_real)v);
        FZ_CHECK(prm_differences(before, after) <= 1u);
    } else {
        FZ_CHECK(prm_differences(before, after) <= RAC_M); /* u_limit_deg: the four surfaces */
    }
    (void)rac_params_check(after); /* the cross-field rules on whatever the table let in */
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader rd = fz_make(data, size);
    rac_params prm;
    const unsigned n = prm_count();

    rac_params_default(&prm);
    FZ_CHECK(rac_params_check(&prm) == RAC_OK);
    while (fz_more(&rd)) {
        const uint8_t op = fz_u8(&rd) % 6u;
        const rac_params before = prm;
        switch (op) {
        case 0: {
            char id[PRM_NAME_MAX];
            fz_bytes(&rd, id, sizeof id);
            const int i = prm_index_id(id);
            if (i >= 0) {
                FZ_CHECK((unsigned)i < n);
                const char *name = prm_name((unsigned)i);
                const size_t len = strlen(name);
                FZ_CHECK(len <= PRM_NAME_MAX && strncasecmp(id, name, len) == 0);
                FZ_CHECK(len == PRM_NAME_MAX || id[len] == '\0');
            }
            break;
        }
        case 1: {
            const unsigned i = fz_u8(&rd) % n;
            char id[PRM_NAME_MAX];
            char junk[PRM_NAME_MAX];
            const char *name = prm_name(i);
            const size_t len = strlen(name);
            fz_bytes(&rd, junk, sizeof junk);
            memcpy(id, junk, sizeof id);
            memcpy(id, name, len);
            if (len < PRM_NAME_MAX) {
                id[len] = '\0';
            }
            FZ_CHECK(prm_index_id(id) == (int)i);
            FZ_CHECK(prm_index(name) == (int)i);
            break;
        }
        case 2:
        case 3: {
            const unsigned i = fz_u8(&rd); /* also past the end of the table */
            const double v = op == 2u ? (double)fz_f32(&rd) : fz_f64(&rd);
            const prm_status st = prm_set_at(&prm, i, v);
            if (i >= n) {
                FZ_CHECK(st != PRM_OK);
            }
            check_write(&before, &prm, st, (int)i, v);
            break;
        }
        case 4: {
            char name[32];
            const size_t len = fz_u8(&rd) % sizeof name;
            fz_bytes(&rd, name, len);
            name[len] = '\0';
            const double v = fz_f64(&rd);
            const prm_status st = prm_set(&prm, name, v);
            const int i = prm_index(name);
            if (st == PRM_OK) {
                FZ_CHECK(i >= 0 || strcasecmp(name, PRM_ALL_SURFACES) == 0);
            }
            check_write(&before, &prm, st, i, v);
            break;
        }
        default: {
            const prm_when when = (prm_when)(fz_u8(&rd) % 4u);
            const rac_mode mode = (rac_mode)(fz_u8(&rd) % 6u);
            const bool neutral = (fz_u8(&rd) & 1u) != 0u;
            const prm_action a = prm_decide(when, mode, neutral);
            if (when == PRM_WHEN_NEVER) {
                FZ_CHECK(a == PRM_REFUSE_READONLY);
            }
            if (when == PRM_WHEN_DISENGAGED && (mode != RAC_MODE_OFF || !neutral)) {
                FZ_CHECK(a == PRM_REFUSE_ENGAGED);
            }
            if (when == PRM_WHEN_NOW) {
                FZ_CHECK(a == PRM_APPLY_NOW);
            }
            break;
        }
        }
        FZ_CHECK(prm_differences(&prm, &prm) == 0u);
    }
    return 0;
}
