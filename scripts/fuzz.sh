#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (only the reader sources, with
# ASan+UBSan) and runs each for a bounded time on its seed corpus in the repo.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 5; 0 only builds and replays the corpus)
#   scripts/fuzz.sh --runs N               (N inputs per target from a fixed seed, a fresh work
#                                           corpus and no address randomisation: nearly the same
#                                           search on every run of the same build, as CI runs it)
# The time-bounded mode explores (a random seed, the work corpus kept between runs in
# build-fuzz/corpus/); the --runs mode is a reproducible gate: what passes here passes in CI.
# A finding (crash, sanitizer report, a non-InputError exception) stops the run
# with status 1 and leaves crash-* in build-fuzz/findings/; copy it to
# fuzz/regressions/ and it becomes a regression test (FuzzRegressions.* replays
# every file there through the readers in the ordinary test suite).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-5}"
runs=""
if [ "${1:-}" = "--runs" ]; then
  runs="${2:?fuzz.sh: --runs needs a count}"
  seconds=1
fi
cxx="${KICKTRACK_FUZZ_CXX:-clang++-14}"
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found (apt-get install clang-14)" >&2; exit 1; }
build="${KICKTRACK_FUZZ_BUILD:-$root/build-fuzz}"
cmake -S "$root/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
cmake --build "$build" -j"$(nproc)"
mkdir -p "$build/findings"
declare -A corpus=([fuzz_read_auto]=read [fuzz_read_hex]=read [fuzz_read_xio]=read [fuzz_read_csv]=read
                   [fuzz_line_parser]=read [fuzz_tracker]=tracker [fuzz_kicks_json]=kicks_json
                   [fuzz_calibration_json]=calibration_json)
targets=(fuzz_read_auto fuzz_read_hex fuzz_read_xio fuzz_read_csv fuzz_line_parser fuzz_tracker fuzz_kicks_json
         fuzz_calibration_json)
for target in "${targets[@]}"; do
  seeds="$root/fuzz/corpus/${corpus[$target]}"
  "$build/$target" -runs=0 "$seeds" "$root/fuzz/regressions" >/dev/null 2>&1 ||
    { echo "fuzz.sh: $target fails on its seed corpus or a regression file" >&2; "$build/$target" -runs=0 "$seeds" "$root/fuzz/regressions"; exit 1; }
done
[ "$seconds" -gt 0 ] || { echo "fuzz.sh: corpus and regressions replayed, no finding"; exit 0; }
# One target per core at a time; each for $seconds s on its seed corpus.
fuzz_one() {
  local target="$1" seeds="$root/fuzz/corpus/${corpus[$1]}" work="$build/corpus/$1"  # work grows between runs
  local bound=(-max_total_time="$seconds") label="${seconds} s"
  if [ -n "$runs" ]; then
    work="$build/corpus-runs/$1"
    rm -rf "$work"
    bound=(-runs="$runs" -seed=1)
    label="$runs runs, seed 1"
  fi
  mkdir -p "$work"
  "${fixed_layout[@]}" "$build/$target" "${bound[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=1024 \
    -artifact_prefix="$build/findings/$target-" -print_final_stats=0 "$work" "$seeds" 2>"$build/$target.log" ||
    { tail -40 "$build/$target.log" >&2; echo "fuzz.sh: $target found a bug: $build/findings/" >&2; return 1; }
  echo "fuzz.sh: $target $label: $(grep -E "^#[0-9]+.*DONE" "$build/$target.log" | tail -1)"
}
# A fixed seed repeats a search only with the same memory layout: libFuzzer's
# features include values that depend on addresses, so --runs turns off address-space
# randomisation for the fuzzer (setarch -R) where the system allows it.
fixed_layout=()
if [ -n "$runs" ] && setarch "$(uname -m)" -R true 2>/dev/null; then fixed_layout=(setarch "$(uname -m)" -R); fi
parallel="$(nproc)"
status=0
for ((i = 0; i < ${#targets[@]}; i += parallel)); do
  pids=()
  for target in "${targets[@]:i:parallel}"; do fuzz_one "$target" & pids+=($!); done
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
done
[ "$status" -eq 0 ] || exit 1
echo "fuzz.sh: no finding"
