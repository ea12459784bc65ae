#!/bin/sh
# the third sweep: block 7 kept on its own states after the trial (prob_keep), then the linear
# probe bound and the report scenarios
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
P="$(dirname "$0")/../../../.venv/bin/python"   # the repository's venv
D=$(dirname "$0")
R="$P $D/run.py"
N="--set select_threshold=1e9 --set prob_on=1 --set prob_keep=1"
$R --label keep_g20_n20 $N
$R --label keep_g20_n20_m15 $N --set prob_margin=1.5
$R --label keep_g20_n16_s2g50 $N --set prob_n=16 --set prob_gain2=0.5
$P $D/probe_oracle.py > $D/out/probe_oracle.txt 2>&1
for m in 0 1.5; do
  echo "== nominal, keep_g20_n20 margin $m" >> $D/out/nominal.txt
  $P $D/nominal.py --set select_threshold=1e9 --set prob_on=1 --set prob_keep=1 --set prob_margin=$m >> $D/out/nominal.txt 2>&1
done
echo "== nominal, default (no probation)" >> $D/out/nominal.txt
$P $D/nominal.py >> $D/out/nominal.txt 2>&1
echo "== nominal, nearest (no probation)" >> $D/out/nominal.txt
$P $D/nominal.py --set select_threshold=1e9 >> $D/out/nominal.txt 2>&1
