#!/bin/bash
# The grid of docs/results/wall_following/README.md: for each odometry (RosAria-style,
# default), world, model and teaching seed, teach once (budgets 20 and 40 min, half the
# autonomous runs from the varied start region) and evaluate both snapshots on 100 varied
# starts with the same odometry. Usage: bash docs/results/wall_following/run_grid.sh OUT_DIR (from the repository root, after
# scripts/setup). Single-threaded and nice'd: the machine is shared.
set -u
B=build/bayes_imitation/devel/lib/bayes_imitation
OUT=${1:?usage: run_grid.sh OUT_DIR}; mkdir -p "$OUT"
W=worlds
for ODO in rosaria default; do
for world in scenario1 scenario2 scenario3 variants/scenario1_shifted variants/scenario2_wide variants/scenario3_large; do
 models="config config_side"; case $world in *scenario3*) models="config config_side side_weighted";; esac
 for M in $models; do for S in 0 1 2; do
  WN=$(basename $world); D=$OUT/${M}_${WN}_${S}_${ODO}; mkdir -p $D
  if [ "$ODO" = rosaria ]; then OA="--odometry-origin start --odometry-scale-error 2 --odometry-drift 1"; else OA=""; fi
  [ -f $D/model_40min.yaml ] || nice -n 10 $B/teach --world $W/$world.yaml --out $D --budgets 20,40 --seed $S --varied-starts 0.5 $OA --feature-model $M --quiet > $D/teach.log 2>&1 || { echo "teach failed $D"; continue; }
  for BUD in 20 40; do
   nice -n 10 $B/evaluate --world $W/$world.yaml --model $D/model_${BUD}min.yaml --trials 100 --starts varied $OA --threads 1 --csv $D/trials_${BUD}.csv --summary $OUT/summary.csv --label "$M,$WN,$S,$ODO,$BUD" > $D/eval_${BUD}.log 2>&1
  done
 done; done
done; done
echo "done: $OUT/summary.csv (the label holds model,world,seed,odometry,minutes)"
