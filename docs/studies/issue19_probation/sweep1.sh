#!/bin/sh
# the first sweep (all 206 wings, one process): nearest pick + the probation's variants
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
P="$(dirname "$0")/../../../.venv/bin/python"   # the repository's venv
R="$P $(dirname "$0")/run.py"
N="--set select_threshold=1e9 --set prob_on=1"
$R --label nearest_off --set select_threshold=1e9
$R --label default_off
$R --label law_g20_n20 $N
$R --label law_g20_n20_ratio $N --set prob_stat=1
$R --label law_g20_n20_s2g50 $N --set prob_n=16 --set prob_gain2=0.5
$R --label law_g10_n16_s2g40 $N --set prob_n=16 --set prob_gain=0.1 --set prob_gain2=0.4
$R --label law_g30_n24 $N --set prob_gain=0.3 --set prob_n=24
$R --label law_g20_n20_m1 $N --set prob_margin=1.0
$R --label law_g20_n20_runnerup $N --set prob_fail=1
$R --label mmfr_g20_n20 $N --set prob_law=0
