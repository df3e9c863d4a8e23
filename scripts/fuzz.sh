#!/usr/bin/env bash
# Builds the libFuzzer target over the trim-loop input (clang, ASan + UBSan) and runs it from the
# seeds in Testing/Fuzz/corpus: ${FUZZ_RUNS:-30000} inputs (two to three minutes here) from random
# seed ${FUZZ_SEED:-1}, so that a run is reproducible, and at most ${FUZZ_SECONDS:-240} s.
# FUZZ_SEED=0 picks a new seed each time, for exploring. A failure (crash, sanitizer report,
# invalid mesh, or a mesh area other than the loops' even-odd area) leaves its input in
# build-fuzz/ (crash-*): copy it into Testing/Fuzz/corpus once fixed, as a regression test.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out="$here/build-fuzz"
rm -rf "$out/corpus"
mkdir -p "$out/corpus"
includes=()
for folder in "$here"/Filters/Core/*/; do includes+=(-I"$folder"); done
clang++ -O1 -g -std=c++17 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  "${includes[@]}" -I"$here/Testing/Core" "$here/Testing/Fuzz/FuzzTrimLoops.cxx" "$here"/Filters/Core/*/*.cxx \
  -o "$out/fuzz-trim-loops"
cp -n "$here"/Testing/Fuzz/corpus/* "$out/corpus/" 2>/dev/null || true
cd "$out"
./fuzz-trim-loops -seed="${FUZZ_SEED:-1}" -runs="${FUZZ_RUNS:-30000}" \
  -max_total_time="${FUZZ_SECONDS:-240}" -timeout=10 -rss_limit_mb=4096 \
  -print_final_stats=1 corpus 2>&1 | tail -n 12
