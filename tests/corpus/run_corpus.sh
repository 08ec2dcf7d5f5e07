#!/usr/bin/env bash
# Corpus test: every regular file under $INKWELL_SHARED_DATA/openexr-images
# (Damaged/ included, whatever its name) must be read or rejected with a
# message by inkwell_corpus_probe, under a 2 GB memory limit and a 30 s (ASan: 120 s)
# timeout per file. Any other outcome (signal, timeout, exit 4, empty message) fails.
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

# The memory limit: 2 GB of address space per file. An AddressSanitizer build reserves terabytes
# of shadow address space at start-up, so there the limit is ASan's own: allocations over 2 GB
# fail (allocator_may_return_null: a null return, as under RLIMIT_AS, not an ASan report).
if nm -D --defined-only "$probe" 2>/dev/null | grep -q ' __asan_init$' ||
   nm --defined-only "$probe" 2>/dev/null | grep -q ' __asan_init$'; then
  export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=2000:allocator_may_return_null=1"
  memory_mb=0
  # ASan makes big allocations slow: Damaged/clusterfuzz-...-4755804284649472 (a 2^24 x 1
  # data window, rejected when its one chunk turns out missing) takes 18 s under ASan on a
  # quiet 2-core machine against 1 s in Release, and went past 30 s in a loaded CI run.
  time_limit=120
  echo "corpus: AddressSanitizer build: memory limit by ASAN_OPTIONS max_allocation_size_mb=2000, timeout $time_limit s"
else
  memory_mb=2000
  time_limit=30
fi

# The probe forks one child per file (its crash, hang or memory stays its own) and prints one
# line per file: "read ...", "rejected FILE: MESSAGE" or "failed FILE: WHAT".
mapfile -d '' files < <(find "$root" -type f -print0 | sort -z)
results=$("$probe" --jobs 2 --timeout "$time_limit" --memory-mb "$memory_mb" "${files[@]}" 2>/dev/null |
          while IFS= read -r line; do
            if [[ $line == "read "* || $line =~ ^rejected\ .+:\ .*[^[:space:]] ]]; then
              printf 'ok   %s\n' "$line"
            else
              printf 'FAIL %s\n' "$line"
            fi
          done)
printf '%s\n' "$results"
total=$(grep -c . <<<"$results")
read_n=$(grep -c '^ok   read ' <<<"$results")
rejected_n=$(grep -c '^ok   rejected ' <<<"$results")
failed_n=$(grep -c '^FAIL ' <<<"$results")
echo "corpus: $total files (of ${#files[@]}), $read_n read, $rejected_n rejected, $failed_n failed"
[[ $total -eq ${#files[@]} && $total -gt 0 && $failed_n -eq 0 ]]
