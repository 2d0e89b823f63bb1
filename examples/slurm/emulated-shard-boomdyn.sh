#!/usr/bin/env bash
# A stand-in for `boomdyn sweep --shard K/N --out DIR` and `boomdyn sweep merge DIR` (issue 14),
# built on the real `boomdyn sweep` (each shard runs the whole sweep and keeps rows i mod N == K;
# merge interleaves them back), so that test-local.sh's sharded step can be exercised before
# the feature exists:  BOOMDYN=examples/slurm/emulated-shard-boomdyn.sh examples/slurm/test-local.sh
# Delete once boomdyn has --shard. BOOMDYN_REAL: the real binary (default target/release, then
# target/debug).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
real=${BOOMDYN_REAL:-$repo/target/release/boomdyn}
[[ -x $real ]] || real=$repo/target/debug/boomdyn
[[ $1 == sweep ]] || exec "$real" "$@"
shift
if [[ ${1:-} == --help ]]; then "$real" sweep --help; echo "      --shard <K/N>  (emulated)"; exit 0; fi
if [[ ${1:-} == merge ]]; then
    d=$2
    shopt -s nullglob
    files=("$d"/sweep.*-of-*.csv)
    n=${#files[@]}
    (( n > 0 )) || { echo "no shards in $d" >&2; exit 1; }
    for k in $(seq 0 $((n - 1))); do
        [[ -f $d/sweep.$k-of-$n.csv ]] || { echo "missing shard $k of $n" >&2; exit 1; }
        cmp -s <(head -1 "$d/sweep.0-of-$n.csv") <(head -1 "$d/sweep.$k-of-$n.csv") ||
            { echo "shard $k header differs" >&2; exit 1; }
    done
    head -1 "$d/sweep.0-of-$n.csv" >"$d/sweep.csv"
    declare -A row
    declare -a len
    for k in $(seq 0 $((n - 1))); do
        mapfile -t lines < <(tail -n +2 "$d/sweep.$k-of-$n.csv")
        len[k]=${#lines[@]}
        for r in "${!lines[@]}"; do row[$k,$r]=${lines[r]}; done
    done
    for ((i = 0; ; i++)); do
        k=$((i % n)) r=$((i / n))
        (( r < len[k] )) || break
        printf '%s\n' "${row[$k,$r]}" >>"$d/sweep.csv"
    done
    exit 0
fi
args=()
shard=
out=
while [[ $# -gt 0 ]]; do
    case $1 in --shard) shard=$2; shift ;; --out) out=$2; shift ;; *) args+=("$1") ;; esac
    shift
done
[[ -n $shard ]] || exec "$real" sweep "${args[@]}" --out "$out"
k=${shard%/*}
n=${shard#*/}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$real" sweep "${args[@]}" --out "$tmp" >/dev/null
awk -v k="$k" -v n="$n" 'NR == 1 || (NR - 2) % n == k' "$tmp/sweep.csv" >"$out/sweep.$k-of-$n.csv"
