#!/bin/sh
# Mach neighbours (the campaign's 0.85-0.95) of each design case, after build_nb.sh
cd "$(git rev-parse --show-toplevel)"
while ! grep -q '^done' docs/studies/issue19_selection/nb/build.log; do sleep 10; done
for c in lco_case4 lco_case5 lco_case3 lco_case2 lco_case1 damage_case1 damage_case2 damage_case3 lco_rbf; do
  for m in 0.86 0.94; do
    f=docs/studies/issue19_selection/nb/$c-M$m.json
    [ -f $f ] || { /usr/bin/time -f "$c M$m %e s" nice -n 10 .venv/bin/hil models build-case --from $c --mach $m --out $f >> docs/studies/issue19_selection/nb/build.log 2>&1; }
  done
done
echo done2 >> docs/studies/issue19_selection/nb/build.log
