#!/usr/bin/env bash
# A/B timing of twinmix builds on a shared machine: runs `twinmix bench` of each binary in turn,
# ROUNDS times, and prints each binary's median wall ms per step and the ratio to the first.
# Interleaving puts both under the same load; the medians of several rounds take out most of
# the rest. Usage: bench/ab.sh "--dp 2 --threads 1" BIN_A BIN_B [...]; ROUNDS (default 5).
set -euo pipefail
args="$1"; shift
rounds="${ROUNDS:-5}"
declare -A times
for ((r = 0; r < rounds; ++r)); do
  for b in "$@"; do
    ms=$("$b" bench $args --json 2>/dev/null | python3 -c 'import json,sys; d=json.load(sys.stdin); d=d[0] if isinstance(d,list) else d; print(d["seconds_per_step_median"]*1e3)')
    times[$b]="${times[$b]:-} $ms"
  done
done
first=""
for b in "$@"; do
  med=$(echo ${times[$b]} | tr ' ' '\n' | sort -g | awk '{a[NR]=$1} END{print (NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2}')
  [ -z "$first" ] && first=$med
  printf '%-50s median %8.2f ms/step  (%s)  ratio to first %.3f\n' "$b" "$med" "${times[$b]}" "$(echo "$med / $first" | bc -l)"
done
