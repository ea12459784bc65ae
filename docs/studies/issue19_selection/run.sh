#!/bin/sh
# docs/studies/issue19_selection/run.sh NAME [--set ...]: one offline campaign, outputs in docs/studies/issue19_selection/out/NAME.{txt,json}
n=$1; shift
cd "$(git rev-parse --show-toplevel)" && exec flock docs/studies/issue19_selection/out/.lock nice -n 10 .venv/bin/python tools/offline_campaign.py --jobs 2 --json docs/studies/issue19_selection/out/$n.json "$@" > docs/studies/issue19_selection/out/$n.txt 2>&1
