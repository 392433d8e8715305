#!/usr/bin/env bash
# Throughput benchmark (measures, asserts nothing): the DualSPHysics CaseDambreakVal2D settings
# (scenes/dam_break_dualsphysics_2d.json) at three resolutions for a fixed number of steps,
# with 1 and 2 threads. Prints particles, steps, force evaluations, wall time,
# particle-steps/s and particle-force-evaluations/s.
#
#   tools/bench_throughput.sh [STEPS]        fixed-step ladder (default 200 steps)
#   tools/bench_throughput.sh --window       the first 0.1 s at dp = 0.005 m with 2 threads
#   tools/bench_throughput.sh --viscosity [STEPS] [impulse run options...]
#                                            viscosity models and the Bonet-Lok correction,
#                                            dp = 0.01 m, 2 threads (default 300 steps); e.g.
#                                            --set /density_filter/delta_sph=0 to time the pair
#                                            pass without density diffusion, --threads is not
#                                            accepted (THREADS=1 in the environment instead)
#   tools/bench_throughput.sh --3d [STEPS]   SPHERIC Test 2 (scenes/spheric_test2_3d.json) at
#                                            dp = 0.055 and 0.0389 m beside the 2D dam break at
#                                            dp = 0.00707 m with Test 2's integrator, 1 and 2
#                                            threads (default 200 steps);
#                                            adds the neighbour-list entries per particle, the
#                                            pair pass's time per listed entry (its seconds over
#                                            entries x particles x evaluations, the list at the
#                                            end) and the peak memory per particle
#   tools/bench_throughput.sh --shared [END] [impulse run options...]
#                                            a run on a shared machine: the same 2-thread run
#                                            (dp = 0.02 m to END s of simulated time, default
#                                            0.1) alone, two at once, and beside a CPU-bound
#                                            busy loop; prints each wall time (the whole
#                                            process, from outside) and its ratio to alone
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
impulse="${IMPULSE:-$here/build/impulse}"
scene="$here/scenes/dam_break_dualsphysics_2d.json"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

run() {  # threads dp extra-args...
  local threads=$1 dp=$2
  shift 2
  "$impulse" run "$scene" --quiet --threads "$threads" --out "$out/run" --set /particle_spacing="$dp" \
    --set /output/interval=1000 "$@" 2>&1 |
    awk -v threads="$threads" -v dp="$dp" '
      /^simulated/ { wall = $5; steps = $10; evals = $12; particles = $15 }
      /^throughput/ { ps = $2; pfe = $4 }
      END { printf "%-8s %-7s %10s %8s %8s %10s %14s %14s\n", dp, threads, particles, steps, evals, wall, ps, pfe }'
}

if [ "${1:-}" = "--3d" ]; then
  steps="${2:-200}"
  printf "%-8s %-7s %-7s %10s %8s %10s %14s %12s %14s %12s\n" "case" "dp_m" "threads" "particles" "steps" "wall_s" \
    "particle_st/s" "entries/pt" "pair_ns/entry" "bytes/pt"
  # The 2D case with Test 2's integrator (kick-drift-kick at CFL 0.8): the same pair pass (Wendland
  # C2, artificial viscosity 0.02, delta-SPH 0.1) in both dimensions.
  kdk="--set '/time={\"integrator\": \"kick_drift_kick\", \"cfl\": 0.8, \"end\": 1.5}'"
  for spec in "2D $scene 0.00707 $kdk" "3D $here/scenes/spheric_test2_3d.json 0.055" \
              "3D $here/scenes/spheric_test2_3d.json 0.0389"; do
    eval "set -- $spec"
    for threads in 1 2; do
      "$impulse" run "$2" --quiet --threads "$threads" --out "$out/run" --set /particle_spacing="$3" \
        --set /output/interval=1000 --max-steps "$steps" "${@:4}" 2>&1 |
        awk -v case="$1" -v threads="$threads" -v dp="$3" '
          /^simulated/ { wall = $5; steps = $10; evals = $12; particles = $15 }
          /^throughput/ { ps = $2 }
          /^memory/ { bytes = $(NF - 3) }
          /^neighbours:/ { entries = $2 }
          /density rate \+ forces/ { pair = $(NF - 3) }
          END { printf "%-8s %-7s %-7s %10s %8s %10s %14s %12s %14.2f %12s\n", case, dp, threads, particles, steps,
                       wall, ps, entries, 1e9 * pair / (entries * particles * evals), bytes }'
    done
  done
  exit 0
fi
if [ "${1:-}" = "--shared" ]; then
  end=0.1
  if [ $# -ge 2 ] && [ "${2#-}" = "$2" ]; then end=$2; shift 2; else shift; fi
  timed() {  # wall seconds of one whole run, from outside; tag names its output directory
    local tag=$1 start
    shift
    start=$(date +%s.%N)
    "$impulse" run "$scene" --quiet --threads 2 --out "$out/$tag" --set /particle_spacing=0.02 \
      --set /output/interval=1000 --set /time/end="$end" "$@" >/dev/null 2>&1
    awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }'
  }
  printf "%-28s %10s %10s\n" "case" "wall_s" "vs_alone"
  alone=$(timed alone "$@")
  printf "%-28s %10s %10s\n" "alone" "$alone" "1.00"
  timed first "$@" >"$out/first.wall" &
  first=$!
  timed second "$@" >"$out/second.wall" &
  second=$!
  wait "$first" "$second"
  for which in first second; do
    wall=$(cat "$out/$which.wall")
    printf "%-28s %10s %10s\n" "two at once, $which" "$wall" "$(awk -v a="$wall" -v b="$alone" 'BEGIN { printf "%.2f", a / b }')"
  done
  sh -c 'while :; do :; done' &
  busy=$!
  trap 'kill "$busy" 2>/dev/null; rm -rf "$out"' EXIT
  wall=$(timed busy "$@")
  kill "$busy"
  printf "%-28s %10s %10s\n" "beside a busy loop" "$wall" "$(awk -v a="$wall" -v b="$alone" 'BEGIN { printf "%.2f", a / b }')"
  exit 0
fi
printf "%-8s %-7s %10s %8s %8s %10s %14s %14s\n" "dp_m" "threads" "particles" "steps" "evals" "wall_s" \
  "particle_st/s" "part_force/s"
if [ "${1:-}" = "--window" ]; then
  run 2 0.005 --set /time/end=0.1
  exit 0
fi
if [ "${1:-}" = "--viscosity" ]; then
  steps="${2:-300}"
  shift $(( $# >= 2 ? 2 : 1 ))
  threads="${THREADS:-2}"
  for spec in '{"model":"artificial","alpha":0.02}' \
              '{"model":"laminar"}' '{"model":"laminar","correction":"bonet_lok"}' \
              '{"model":"laminar_sps"}' '{"model":"laminar_sps","correction":"bonet_lok"}' \
              '{"model":"laminar","laminar_form":"stress"}' '{"model":"laminar","laminar_form":"stress","correction":"bonet_lok"}' \
              '{"model":"laminar","laminar_form":"central"}' '{"model":"laminar_sps","laminar_form":"central"}' \
              '{"model":"laminar","laminar_form":"central","isotropic_weights":true}' \
              '{"model":"laminar_sps","laminar_form":"central","isotropic_weights":true}'; do
    best=""
    for repeat in 1 2 3; do  # best of three: short runs on a shared machine are noisy
      line=$(run "$threads" 0.01 --max-steps "$steps" --set "/viscosity=$spec" "$@")
      wall=$(echo "$line" | awk '{print $6}')
      if [ -z "$best" ] || awk -v a="$wall" -v b="$(echo "$best" | awk '{print $6}')" 'BEGIN {exit !(a < b)}'; then
        best="$line"
      fi
    done
    printf "%s   %s\n" "$best" "$spec"
  done
  exit 0
fi
steps="${1:-200}"
for dp in 0.01414 0.00707 0.003536; do  # about 10k, 40k and 160k fluid particles
  for threads in 1 2; do
    run "$threads" "$dp" --max-steps "$steps"
  done
done
