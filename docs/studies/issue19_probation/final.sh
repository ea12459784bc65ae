#!/bin/sh
# the linear probe bound and the report scenarios under the two best variants and the baselines
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
P="$(dirname "$0")/../../../.venv/bin/python"   # the repository's venv
D=$(dirname "$0")
N="--set select_threshold=1e9 --set prob_on=1"
: > $D/out/nominal.txt
echo "== nominal, law_g20_n20_m15" >> $D/out/nominal.txt
$P $D/nominal.py $N --set prob_margin=1.5 >> $D/out/nominal.txt 2>&1
echo "== nominal, law_g30_n24_m1" >> $D/out/nominal.txt
$P $D/nominal.py $N --set prob_gain=0.3 --set prob_n=24 --set prob_margin=1.0 >> $D/out/nominal.txt 2>&1
echo "== nominal, default (no probation)" >> $D/out/nominal.txt
$P $D/nominal.py >> $D/out/nominal.txt 2>&1
echo "== nominal, nearest (no probation)" >> $D/out/nominal.txt
$P $D/nominal.py --set select_threshold=1e9 >> $D/out/nominal.txt 2>&1
$P $D/probe_oracle.py > $D/out/probe_oracle.txt 2>&1
