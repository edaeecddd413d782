#!/usr/bin/env bash
# Benchmark (not a test) of one run split over MPI ranks against the same run on one rank: the 3D
# bonded block of cases/compression/cube-3d.toml grown to SIZE mm a side (default 60 mm: about
# 210,000 spheres) under the platen at 10 1/s for STEPS steps, as 1 rank x 1 thread, 2 ranks x 1
# thread and 1 rank x 2 threads, in ROUNDS interleaved rounds (this machine's speed swings by 2x from
# minute to minute: compare within a round). Prints per run the stepping time (the specimen's build
# excluded), ns per particle-step, and the run's own account of its exchanges per step: the halo
# (forces up between the colours, the first block's spheres down after the leapfrog), the block
# sums, and the whole state shared at rebuilds; the engine memory of the rank that holds most, and the
# largest peak resident memory of the ranks' processes (the specimen's build included).
# The three runs' series must be identical (checked).
#   bench/split_run.sh [SIZE_MM] [STEPS] [ROUNDS]      e.g. bench/split_run.sh 60 2000 2
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
size="${1:-60}"
steps="${2:-2000}"
rounds="${3:-2}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
sets=(--set "particles.generate.size=[\"$size mm\", \"$size mm\", \"$size mm\"]" --set "stop.steps=$steps"
      --set "output.sample_every=$((steps / 4))")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf "| round | ranks x threads | spheres | steps | stepping [s] | ns / particle-step | halo [ms/step] | block sums [ms/step] | shared state [ms/step] | engine MB a rank | peak resident MB a rank |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|\n"
for round in $(seq 1 "$rounds"); do
  for config in "1 1" "2 1" "1 2"; do
    read -r ranks threads <<<"$config"
    out="$work/r$round-$ranks-$threads"
    launcher=()
    [ "$ranks" -gt 1 ] && launcher=(mpirun -np "$ranks" --oversubscribe)
    log="$("${launcher[@]}" "$root/build/kolsky" run "$root/cases/compression/cube-3d.toml" -q --fixed-threads \
           --threads "$threads" -o "$out" "${sets[@]}")"
    wall=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\2/p' <<<"$log")
    mps=$(sed -n 's/.*(\([0-9.e+-]*\) M particle-steps\/s.*/\1/p' <<<"$log")
    n=$(awk -v m="$mps" -v s="$steps" -v w="$wall" 'BEGIN{printf "%d", m * 1e6 * w / s + 0.5}')
    ns=$(awk -v m="$mps" 'BEGIN{printf "%.1f", 1e3 / m}')
    halo=$(sed -n 's/.*): halo \([0-9.e+-]*-[0-9.e+-]*\) ms.*/\1/p' <<<"$log")
    sums=$(sed -n 's/.*block sums \([0-9.e+-]*-[0-9.e+-]*\) ms.*/\1/p' <<<"$log")
    state=$(sed -n 's/.*shared state \([0-9.e+-]*-[0-9.e+-]*\) ms.*/\1/p' <<<"$log")
    memory=$(sed -n 's/^  engine memory \([0-9.e+-]*\) MB.*/\1/p' <<<"$log")
    most=$(sed -n 's/.* \([0-9.e+-]*\) MB on the rank that holds most.*/\1/p' <<<"$log")
    resident=$(sed -n 's/^  peak resident memory \([0-9.e+-]*\) MB.*/\1/p' <<<"$log")
    printf "| %s | %s x %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" "$round" "$ranks" "$threads" "$n" "$steps" "$wall" "$ns" \
      "${halo:--}" "${sums:--}" "${state:--}" "${most:-$memory}" "${resident:--}"
    if [ "$config" != "1 1" ] && ! cmp -s "$work/r$round-1-1/series.csv" "$out/series.csv"; then
      echo "split_run.sh: the series of $ranks ranks x $threads threads differs from 1 x 1" >&2
      exit 1
    fi
  done
done
