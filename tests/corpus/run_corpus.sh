#!/usr/bin/env bash
# Corpus test: every regular file under $INKWELL_SHARED_DATA/openexr-images
# (Damaged/ included, whatever its name) must be read or rejected with a
# message by inkwell_corpus_probe, under a 2 GB memory limit and a 30 s (ASan: 120 s)
# timeout. Any other outcome (signal, timeout, exit 4, empty message) fails.
# Exit 77 (skip) without shared data, unless CI=true.
set -u
probe=${1:?usage: run_corpus.sh PATH/TO/inkwell_corpus_probe}
root=${INKWELL_SHARED_DATA:-}/openexr-images
if [[ -z ${INKWELL_SHARED_DATA:-} || ! -d $root ]]; then
  if [[ ${CI:-} == true ]]; then
    echo "corpus: CI=true but $root is missing" >&2
    exit 1
  fi
  echo "corpus: skipped, no shared data at '$root'"
  exit 77
fi

# The memory limit: 2 GB of address space. An AddressSanitizer build reserves terabytes of
# shadow address space at start-up, so there the limit is ASan's own: allocations over 2 GB
# fail (allocator_may_return_null: a null return, as under ulimit, not an ASan report).
if nm -D --defined-only "$probe" 2>/dev/null | grep -q ' __asan_init$' ||
   nm --defined-only "$probe" 2>/dev/null | grep -q ' __asan_init$'; then
  export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=2000:allocator_may_return_null=1"
  memory_limit=unlimited
  # ASan makes big allocations slow: Damaged/clusterfuzz-...-4755804284649472 (a 2^24 x 1
  # data window, rejected when its one chunk turns out missing) takes 18 s under ASan on a
  # quiet 2-core machine against 1 s in Release, and went past 30 s in a loaded CI run.
  time_limit=120
  echo "corpus: AddressSanitizer build: memory limit by ASAN_OPTIONS max_allocation_size_mb=2000, timeout $time_limit s"
else
  memory_limit=2000000
  time_limit=30
fi
export memory_limit time_limit

run_one() {
  local probe=$1 file=$2 out rc
  out=$(ulimit -v "$memory_limit"; timeout "$time_limit" "$probe" "$file" 2>/dev/null)
  rc=$?
  out=${out%%$'\n'*}
  if [[ $rc -eq 0 && $out == "read "* ]]; then
    printf 'ok   %s\n' "$out"
  elif [[ $rc -eq 3 && $out =~ ^rejected\ .+:\ .*[^[:space:]] ]]; then
    printf 'ok   %s\n' "$out"
  else
    printf 'FAIL %s: exit %d: %s\n' "$file" "$rc" "${out:-<no output>}"
  fi
}
export -f run_one

results=$(find "$root" -type f -print0 | sort -z |
          xargs -0 -n1 -P2 bash -c 'run_one "$0" "$1"' "$probe")
printf '%s\n' "$results"
total=$(grep -c . <<<"$results")
read_n=$(grep -c '^ok   read ' <<<"$results")
rejected_n=$(grep -c '^ok   rejected ' <<<"$results")
failed_n=$(grep -c '^FAIL ' <<<"$results")
echo "corpus: $total files, $read_n read, $rejected_n rejected, $failed_n failed"
[[ $total -gt 0 && $failed_n -eq 0 ]]
