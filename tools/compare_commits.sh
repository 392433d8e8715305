#!/usr/bin/env bash
# Are the results of two builds bit-identical? Runs every shipped scene for a number of steps on
# one thread with each build and compares every file the runs write (frames, collections,
# diagnostics.csv, body CSVs, measurements) byte for byte.
#
#   tools/compare_commits.sh OLD [NEW] [--steps N] [--threads N]
#
# OLD and NEW are each a commit (built here in a worktree under build-compare/) or the path of an
# `impulse` binary; NEW defaults to ./build/impulse. Prints one line per scene and exits non-zero
# if any scene differs. --threads runs both builds on N threads instead (results do not depend
# on the thread count, so a build must match the other on any).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
steps=200
threads=1
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
[ ${#args[@]} -ge 1 ] || { echo "usage: $0 OLD [NEW] [--steps N] [--threads N]" >&2; exit 2; }
old=${args[0]}
new=${args[1]:-build/impulse}
work="$root/build-compare"
mkdir -p "$work"

# A binary for a commit or a path.
binary_for() {
  local what=$1
  if [ -x "$what" ] && [ ! -d "$what" ]; then (cd "$(dirname "$what")" && echo "$(pwd)/$(basename "$what")"); return; fi
  local commit
  commit=$(git rev-parse --verify "$what^{commit}") || { echo "not a binary or a commit: $what" >&2; exit 2; }
  local tree="$work/tree-${commit:0:12}"
  if [ ! -x "$tree/build/impulse" ]; then
    [ -d "$tree" ] || git worktree add --detach "$tree" "$commit" >&2
    cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >&2
    cmake --build "$tree/build" -j2 --target impulse_cli >&2
  fi
  echo "$tree/build/impulse"
}

old_bin=$(binary_for "$old")
new_bin=$(binary_for "$new")
echo "old: $old_bin"
echo "new: $new_bin"
echo "$steps steps of every shipped scene on $threads thread(s)"
differ=0
for scene in scenes/*.json; do
  name=$(basename "$scene" .json)
  failed=""
  for side in old new; do
    bin=${side}_bin
    rm -rf "$work/out-$side/$name"
    OMP_NUM_THREADS=$threads "${!bin}" run "$scene" --threads "$threads" --max-steps "$steps" --quiet \
      --out "$work/out-$side/$name" > "$work/out-$side-$name.log" 2>&1 || failed="$failed $side"
  done
  # A scene the old build refuses as input (exit code 2: e.g. one of a newer feature) has
  # nothing to compare with; any other failure is a difference.
  if [ "$failed" = " old" ] && grep -q "impulse: error:" "$work/out-old-$name.log"; then
    printf '%-34s new: the old build refuses it (%s)\n' "$name" "$(grep -m1 'impulse: error:' "$work/out-old-$name.log" | cut -c1-80)"
    continue
  fi
  if [ -n "$failed" ]; then
    printf '%-34s DIFFERS: the%s build failed (see %s)\n' "$name" "$failed" "$work/out-<side>-$name.log"
    differ=1
    continue
  fi
  files=$(cd "$work/out-old/$name" && find . -type f ! -name '*.bin' | sort)
  count=0 bad=""
  for f in $files; do
    count=$((count + 1))
    cmp -s "$work/out-old/$name/$f" "$work/out-new/$name/$f" || bad="$bad ${f#./}"
  done
  extra=$(cd "$work/out-new/$name" && find . -type f ! -name '*.bin' | sort | diff - <(echo "$files") | grep -c '^<' || true)
  if [ -z "$bad" ] && [ "$extra" = 0 ]; then
    printf '%-34s identical (%d files)\n' "$name" "$count"
  else
    printf '%-34s DIFFERS:%s%s\n' "$name" "$bad" "$([ "$extra" = 0 ] || echo " (+$extra files only in new)")"
    differ=1
  fi
done
exit $differ
