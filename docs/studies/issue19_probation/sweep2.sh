#!/bin/sh
# the second sweep (all 206 wings, one process): the trial with block 7 on its own states
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
R="$(dirname "$0")/../../../.venv/bin/python $(dirname "$0")/run.py"
N="--set select_threshold=1e9 --set prob_on=1"
$R --label law_g20_n20 $N
$R --label law_g20_n20_m15 $N --set prob_margin=1.5
$R --label law_g20_n16_s2g50 $N --set prob_n=16 --set prob_gain2=0.5
$R --label law_g20_n20_ratio $N --set prob_stat=1
$R --label law_g30_n24_m1 $N --set prob_gain=0.3 --set prob_n=24 --set prob_margin=1.0
$R --label law_g10_n12_s2g40_m05 $N --set prob_gain=0.1 --set prob_n=12 --set prob_gain2=0.4 --set prob_margin=0.5
