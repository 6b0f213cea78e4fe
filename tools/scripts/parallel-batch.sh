#!/usr/bin/env bash
# Spreads a glossa job file over machines with GNU Parallel: SHARDS runs of
# `glossa batch --shard I/SHARDS --resume`, one per machine slot of the ssh login file
# (`parallel --slf`; a line `:` is this machine, `4/user@host` a host taking 4 shards at once).
# Each shard runs its jobs on all the cores of its machine (glossa batch --jobs). The job
# file, its outputs and glossa must be at the same path on every machine (a shared file system).
#   tools/scripts/parallel-batch.sh sweep.jsonl 8 hosts.txt
# GLOSSA: the glossa program (default: glossa on PATH). Other arguments go to glossa batch.
set -euo pipefail
jobs_file=${1:?usage: parallel-batch.sh JOBS.jsonl SHARDS SSHLOGINFILE [glossa batch options]}
shards=${2:?number of shards}
logins=${3:?ssh login file (a line ':' = this machine)}
shift 3
jobs_file=$(realpath "$jobs_file")
glossa=$(command -v "${GLOSSA:-glossa}")
# -j1: one shard per slot at a time (the shard itself uses every core); --halt never: every
# shard runs even when one fails; its exit status counts the failed shards.
parallel --will-cite --slf "$logins" -j1 --halt never --wd "$PWD" --tag \
  "$glossa" batch "$jobs_file" --shard {}/"$shards" --resume "$@" ::: $(seq "$shards")
