#!/bin/sh
# study/run.sh NAME [--set ...]: one offline campaign, outputs in study/out/NAME.{txt,json}
n=$1; shift
cd /work/h19 && exec flock study/out/.lock nice -n 10 .venv/bin/python tools/offline_campaign.py --jobs 2 --json study/out/$n.json "$@" > study/out/$n.txt 2>&1
