#!/usr/bin/env bash
# The cluster recipes: tools/scripts/parallel-batch.sh (GNU Parallel, here on this machine only: an ssh
# login file holding ':') and tools/scripts/slurm-batch.sh run by hand with the array variables Slurm
# would set. Both must run every job exactly once, with the bytes of a plain `glossa batch`.
# Usage: test_cluster.sh PATH/TO/glossa      Prints 'N passed, N failed'; exit 1 on any failure.
set -u
G=${1:?usage: test_cluster.sh GLOSSA}
TOOLS=$(cd "$(dirname "$0")/../../tools/scripts" && pwd)
EX=$(cd "$(dirname "$0")/../../acoustics/examples" && pwd)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
pass=0; fail=0
ok()  { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
N=6
make_jobs() {  # folder: N quick jobs (five tubes, a render)
  mkdir -p "$1"; cp "$EX/two_tube_a.csv" "$EX/two_tube_i.csv" "$1/"
  cp "$(dirname "$0")/../../scores/examples/kak.score" "$1/"
  for f0 in 80 100 120; do for v in a i; do
    [ $v$f0 = i120 ] && continue
    echo "{\"tube\": \"two_tube_$v.csv\", \"f0\": $f0, \"duration\": 0.1, \"o\": \"out/${v}_$f0.wav\"}"
  done; done >"$1/jobs.jsonl"
  echo '{"render": "kak.score", "rate": 3, "o": "out/kak3.wav"}' >>"$1/jobs.jsonl"
}
same_as_plain() {  # folder
  [ "$(ls "$1/out" | wc -l)" -eq $N ] || return 1
  for f in "$T/plain/out"/*; do cmp -s "$f" "$1/out/$(basename "$f")" || return 1; done
}
ran_once() {  # log files…: the job lines run, each exactly once
  [ "$(cat "$@" | sed -n 's/.*ok .* line \([0-9]*\):.*/\1/p' | sort -n | tr '\n' ' ')" = "$(seq -s ' ' $N) " ]
}
make_jobs "$T/plain"; "$G" batch "$T/plain/jobs.jsonl" >/dev/null 2>&1 || bad "plain batch"

# GNU Parallel, 3 shards over the login file ':' (this machine, no ssh).
if command -v parallel >/dev/null; then
  make_jobs "$T/p"; echo ':' >"$T/hosts"
  GLOSSA=$G bash "$TOOLS/parallel-batch.sh" "$T/p/jobs.jsonl" 3 "$T/hosts" >"$T/p.out" 2>&1 && ok || bad "parallel-batch.sh: $(tail -3 "$T/p.out")"
  ran_once "$T/p.out" && ok || bad "GNU Parallel shards ran: $(sed -n 's/.*ok .* line \([0-9]*\):.*/\1/p' "$T/p.out" | tr '\n' ' ')"
  [ "$(grep -c 'batch: [0-9]* jobs:' "$T/p.out")" -eq 3 ] && ok || bad "three shards, three summaries"
  same_as_plain "$T/p" && ok || bad "GNU Parallel outputs differ from a plain batch"
else
  bad "GNU Parallel (Debian package parallel) is not installed"
fi

# Slurm: the array tasks of `sbatch --array=1-3`, run one after the other by hand; then an
# array numbered from 0, and a resubmission that finds everything complete.
make_jobs "$T/s"
for i in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=1 SLURM_CPUS_PER_TASK=2 GLOSSA=$G \
    bash "$TOOLS/slurm-batch.sh" "$T/s/jobs.jsonl" >"$T/s$i.out" 2>&1 || bad "slurm task $i: $(tail -2 "$T/s$i.out")"
done
ran_once "$T"/s[123].out && ok || bad "Slurm tasks ran: $(cat "$T"/s[123].out | sed -n 's/^ok .* line \([0-9]*\):.*/\1/p' | tr '\n' ' ')"
same_as_plain "$T/s" && ok || bad "Slurm outputs differ from a plain batch"
make_jobs "$T/z"
for i in 0 1; do
  SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0 GLOSSA=$G bash "$TOOLS/slurm-batch.sh" "$T/z/jobs.jsonl" >"$T/z$i.out" 2>&1
done
ran_once "$T"/z[01].out && ok || bad "an array numbered from 0: $(cat "$T"/z[01].out)"
SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=3 GLOSSA=$G bash "$TOOLS/slurm-batch.sh" "$T/s/jobs.jsonl" >"$T/again.out" 2>&1 \
  && grep -q '^batch: [0-9]* jobs: 0 ok, [1-9][0-9]* skipped, 0 failed$' "$T/again.out" && ok || bad "resubmitted task: $(cat "$T/again.out")"
env -u SLURM_ARRAY_TASK_ID GLOSSA=$G bash "$TOOLS/slurm-batch.sh" "$T/s/jobs.jsonl" >/dev/null 2>&1 && bad "slurm-batch.sh outside an array should fail" || ok

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
