#!/usr/bin/env bash
# Regenerates every committed figure and comparison of docs/ (the README's tables quote them):
# Fig. 4 on both environments (10 seeds x 500 updates), Figs. 1, 2 and 5.
# The study of the active strategies has its own script: docs/curiosity/study.py.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p babble-cli
B=target/release/babble
JOBS=${JOBS:-2}
for env in vocal arm; do
  $B compare --env $env --seeds 10 --updates 500 --jobs "$JOBS" \
     --out /dev/null --summary docs/compare-$env.json --svg docs/fig4-$env.svg
  $B figure reachable --env $env --out docs/fig1-$env.svg
done
$B figure interest --env arm --updates 600 --out docs/fig2-arm.svg
$B figure model --env vocal --jobs "$JOBS" --out docs/fig5-vocal.svg
