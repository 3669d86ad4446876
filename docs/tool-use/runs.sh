#!/usr/bin/env bash
# The runs of docs/tool-use.md (the study of model babbling on the Arm-Tool-Toy
# environment), written to docs/tool-use/runs/; skips a file that exists.
# About 17 minutes on 2 cores (the flat random goals' nearest-neighbour scan over
# 155 values is quadratic in the iterations: it runs 20,000 iterations).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -p babble-cli
B=target/release/babble
R=docs/tool-use/runs
J=${JOBS:-2}
run() { # name condition distractors seed seeds iterations
  [ -s "$R/$1.json" ] || $B model-babbling --condition "$2" --distractors "$3" --seed "$4" --seeds "$5" --iterations "$6" --jobs "$J" --out "$R/$1.json"
}
# The confirmation: seeds 20-39, every distractor.
run amb-both-20 modular-riac both 20 20 100000
run rmb-both-20 modular-random both 20 20 100000
run motor-both-20 actuator-random both 20 20 100000
run fc-both-20 fixed-curriculum both 20 20 100000
run frgb-both-20 sagg-random both 20 20 20000
# Beside the authors' simulation: seeds 0-4.
run amb-both-0 modular-riac both 0 5 100000
run rmb-both-0 modular-random both 0 5 100000
run motor-both-0 actuator-random both 0 5 100000
run frgb-both-0 sagg-random both 0 5 20000
run fc-both-0 fixed-curriculum both 0 5 100000
# The authors' runs beside were 20,000 long, and a curriculum's phases are fifths of the run.
run fc20k-both-0 fixed-curriculum both 0 5 20000
# Without distractors.
run amb-none-20 modular-riac none 20 20 100000
run rmb-none-20 modular-random none 20 20 100000
