/* test_param_table.c - --param names map onto the rac_params fields. */
#include <math.h>
#include <string.h>

#include "param_table.h"
#include "test_util.h"

int main(void)
{
    rac_params p;
    double v;
    memset(&p, 0, sizeof p);

    CHECK(prm_set(&p, "kappa", 0.25) == PRM_OK && p.kappa == (rac_real)0.25);
    CHECK(prm_set(&p, "window", 32) == PRM_OK && p.window == 32u);
    CHECK(prm_set(&p, "window", 3.5) == PRM_E_VALUE && p.window == 32u);
    CHECK(prm_set(&p, "window", -1) == PRM_E_VALUE);
    CHECK(prm_set(&p, "window", 70000) == PRM_E_VALUE);
    CHECK(prm_set(&p, "guard_regularise", 1) == PRM_OK && p.guard_regularise);
    CHECK(prm_set(&p, "guard_regularise", 0) == PRM_OK && !p.guard_regularise);
    CHECK(prm_set(&p, "guard_bound_adaptation", 2) == PRM_E_VALUE);
    CHECK(prm_set(&p, "u_limit_deg", 8) == PRM_OK);
    CHECK(p.u_limit_deg[0] == 8 && p.u_limit_deg[3] == 8);
    CHECK(prm_set(&p, "u_limit_tef_deg", 5) == PRM_OK);
    CHECK(p.u_limit_deg[1] == 5 && p.u_limit_deg[0] == 8 && p.u_limit_deg[2] == 8);
    CHECK(prm_set(&p, "u_limit_olef_deg", 3) == PRM_OK && p.u_limit_deg[3] == 3);
    CHECK(prm_set(&p, "theta_trust", (double)NAN) == PRM_E_VALUE);
    CHECK(prm_set(&p, "nope", 1) == PRM_E_NAME);
    CHECK(prm_set(&p, "dt", 0.01) == PRM_E_NAME); /* the loop period is not tunable */

    CHECK(prm_get(&p, "window", &v) == PRM_OK && v == 32.0);
    CHECK(prm_get(&p, "kappa", &v) == PRM_OK && v == 0.25);
    CHECK(prm_get(&p, "guard_regularise", &v) == PRM_OK && v == 0.0);
    CHECK(prm_get(&p, "nope", &v) == PRM_E_NAME);

    /* every listed name can be set and read back */
    CHECK(prm_count() >= 10u && prm_name(prm_count()) == NULL);
    for (unsigned i = 0; i < prm_count(); ++i) {
        CHECK(prm_name(i) != NULL);
        CHECK(prm_set(&p, prm_name(i), 1.0) == PRM_OK);
        CHECK(prm_get(&p, prm_name(i), &v) == PRM_OK && v == 1.0);
    }
    return test_report("test_param_table");
}
