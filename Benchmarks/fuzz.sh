#!/usr/bin/env bash
# The longer fuzz run of Testing/Fuzz: builds the targets with clang, ASan,
# UBSan and libFuzzer (in build/fuzz-long: the core, and the VTK modules and
# command line for the cli_ targets), runs each for SECONDS
# (default 600) on a copy of its seed corpus, two at a time, and writes
# Benchmarks/results/fuzz.md: executions, their rate, the corpus reached,
# and the crashes, leaks and UB reports (any of them fails the target; the
# reproducer is kept in build/fuzz-long/findings/).
#
#   Benchmarks/fuzz.sh [SECONDS] [--out FILE]
#   FUZZ_TARGETS="cli_images cli_merge" Benchmarks/fuzz.sh 600 --out FILE   (some targets only)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=600
out=Benchmarks/results/fuzz.md
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    *) seconds="$1"; shift ;;
  esac
done
build=build/fuzz-long
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g"
cmake -S . -B "$build" -G Ninja -DTOPOROOT_CORE_ONLY=ON -DTOPOROOT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null
targets=(ply image_headers xml_nesting csv numbers cli_options cli_images cli_hierarchy cli_merge)
if [[ -n "${FUZZ_TARGETS:-}" ]]; then read -ra targets <<<"$FUZZ_TARGETS"; fi
mkdir -p "$build/findings" "$build/logs"
run_one() {
  local name=$1 seconds=$2 build=$3
  local corpus="$build/corpus-long-$name"
  rm -rf "$corpus"
  mkdir -p "$corpus"
  cp Testing/Fuzz/corpus/"$name"/* "$corpus"/
  # The image targets share their seeds: cli_images starts from image_headers' too.
  [[ $name == cli_images ]] && cp Testing/Fuzz/corpus/image_headers/* "$corpus"/
  local status=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1 LSAN_OPTIONS=suppressions=Testing/Fuzz/lsan.supp \
    "$build/bin/fuzz_$name" -max_total_time="$seconds" \
    -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 -close_fd_mask=1 \
    -artifact_prefix="$build/findings/$name-" "$corpus" >"$build/logs/$name.log" 2>&1 || status=$?
  echo "$status" >"$build/logs/$name.status"
  ls "$corpus" | wc -l >"$build/logs/$name.corpus"
}
export -f run_one
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c "run_one {} $seconds $build"
{
  echo "Fuzzing (\`Benchmarks/fuzz.sh $seconds\`): libFuzzer with ASan and UBSan, clang $(clang --version | head -1 | sed 's/.*version \([0-9.]*\).*/\1/'), two targets at a time on $(nproc) cores, $(date -u +%Y-%m-%d)."
  echo
  echo "| target | seconds | executions | per second | corpus (seeds) | crashes, leaks, UB |"
  echo "|---|---|---|---|---|---|"
  for name in "${targets[@]}"; do
    log="$build/logs/$name.log"
    runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
    took=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | tail -1 | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo "$seconds")
    status=$(cat "$build/logs/$name.status")
    found=$([ "$status" -eq 0 ] && echo 0 || echo "FOUND (exit $status, see $build/findings)")
    seeds=$(ls Testing/Fuzz/corpus/"$name" $([[ $name == cli_images ]] && echo Testing/Fuzz/corpus/image_headers) | grep -vc -e '^$' -e ':$')
    echo "| $name | $took | $runs | $((runs / (took > 0 ? took : 1))) | $(cat "$build/logs/$name.corpus") ($seeds) | $found |"
  done
} >"$out"
cat "$out"
