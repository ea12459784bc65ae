#!/bin/sh
# the robust gains of study B on the design set built so far (docs/studies/issue19_selection/nb), one case at a time
cd "$(git rev-parse --show-toplevel)"
R="env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 nice -n 10 .venv/bin/python docs/studies/issue19_selection/robust_design.py"
$R lco_case4 --kinds k0.9,k1.1,d0,d1 --out docs/studies/issue19_selection/designs/rkd2.json
$R damage_case3 --kinds k0.9,d0,d1 --out docs/studies/issue19_selection/designs/rkd2.json
$R damage_case2 --kinds k0.9,d0 --out docs/studies/issue19_selection/designs/rkd2.json
$R lco_case5 --kinds k0.9,k1.1,d0 --out docs/studies/issue19_selection/designs/rkd2.json
$R lco_case3 --kinds k0.9,k1.1,d0 --out docs/studies/issue19_selection/designs/rkd2.json
