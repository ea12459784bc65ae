/*
 * rac_access.c - the core's read accessors (rac_controller.h): what the ports and the
 * binding may read of the caller-owned controller. In a file of their own so that the
 * fake core of the port tests (tests/fakes) links these very functions instead of copies.
 * Each is O(1).
 */
#include "rac/rac_controller.h"

#include <stddef.h>

const rac_report *rac_get_report(const rac_controller *c)
{
    return &c->rep;
}

const rac_params *rac_get_params(const rac_controller *c)
{
    return &c->prm;
}

uint8_t rac_get_p(const rac_controller *c)
{
    return c->design != NULL ? c->design->p : 0u;
}

uint8_t rac_get_q(const rac_controller *c)
{
    return c->design != NULL ? c->design->q : 0u;
}

const rac_design *rac_get_design(const rac_controller *c)
{
    return c->design;
}

const rac_real *rac_get_theta(const rac_controller *c)
{
    return &c->mpe.theta[0][0];
}
