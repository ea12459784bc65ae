#!/bin/sh
# neighbour wings of each design case for the robust gain design (study B)
cd "$(git rev-parse --show-toplevel)"
for c in lco_case1 lco_case2 lco_case3 lco_case4 lco_case5 damage_case1 damage_case2 damage_case3 lco_rbf; do
  for s in 0.9 1.1; do
    f=docs/studies/issue19_selection/nb/$c-k$s.json
    [ -f $f ] || { /usr/bin/time -f "$c k$s %e s" nice -n 10 .venv/bin/hil models build-case --from $c --stiffness-scale $s --out $f >> docs/studies/issue19_selection/nb/build.log 2>&1; }
  done
done
for c in lco_case1 lco_case2 lco_case3 lco_case4 lco_case5 damage_case1 damage_case2 damage_case3 lco_rbf; do
  f=docs/studies/issue19_selection/nb/$c-e0.7.json
  [ -f $f ] || { /usr/bin/time -f "$c e0.7 %e s" nice -n 10 .venv/bin/hil models build-case --from $c --set surface_effectiveness.ail=0.7 --set surface_effectiveness.tef=0.7 --out $f >> docs/studies/issue19_selection/nb/build.log 2>&1; }
done
echo done >> docs/studies/issue19_selection/nb/build.log
