#!/usr/bin/env bash
# tsun-task runs tsun with glibc's malloc on huge pages (GLIBC_TUNABLES glibc.malloc.hugetlb=1),
# after any tunables the job already has, and not at all with TSUN_MALLOC_HUGETLB=0. A stand-in
# for tsun prints the variable it was given.
#   tests/farm/task_env_test.sh SOURCE_DIR
set -euo pipefail
src=${1:?source dir}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
printf '#!/bin/sh\necho "tunables=[$GLIBC_TUNABLES]"\n' >"$scratch/tsun"
chmod +x "$scratch/tsun"
run() {
  env -u GLIBC_TUNABLES -u TSUN_MALLOC_HUGETLB TSUN_BIN="$scratch/tsun" TSUN_SCENE=shot.yaml TSUN_FIRST=1 TSUN_LAST=1 TSUN_CHUNK=1 \
    TSUN_STEP=1 SLURM_ARRAY_TASK_ID=0 "$@" "$src/pipeline/slurm/tsun-task" | grep '^tunables='
}
fail=0
expect() {
  if [ "$1" != "$2" ]; then echo "FAIL: $3: got '$1', want '$2'"; fail=1; else echo "ok: $3"; fi
}
expect "$(run)" "tunables=[glibc.malloc.hugetlb=1]" "no tunables before"
expect "$(run GLIBC_TUNABLES=glibc.malloc.arena_max=2)" \
  "tunables=[glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1]" "the job's own kept"
expect "$(run TSUN_MALLOC_HUGETLB=0)" "tunables=[]" "TSUN_MALLOC_HUGETLB=0"
exit $fail
